#pragma once
// Where the project's run-time modules (libogsgg_cmd_*.so, libogsgg_imagecodecs.so) are. Looked up
// explicitly rather than through the run path alone: the sanitizers' dlopen interceptor loses the
// caller's RUNPATH, and packagers strip run paths.

#include <string>

namespace ogsgg {

/** The path to dlopen for a module file name: $OGSGG_MODULE_DIR/file, else the folder of the object
 *  that holds this code (a module finds its siblings), else the build tree's lib/ (where CMake puts
 *  them), else the bare name (the run path and LD_LIBRARY_PATH decide). */
std::string modulePath(const std::string& file);

}  // namespace ogsgg
