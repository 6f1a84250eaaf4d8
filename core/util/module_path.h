#pragma once
// Where the project's run-time modules (libogsgg_cmd_*.so, libogsgg_imagecodecs.so) and its data
// (resources/, ontologies/, sample_data/) are, in the build tree and in an installed prefix. Looked up
// explicitly rather than through the run path alone: the sanitizers' dlopen interceptor loses the
// caller's RUNPATH, and packagers strip run paths. Installed lookups are relative to the executable,
// so a prefix can be moved (`cmake --install --prefix`, a package's /usr).

#include <string>

namespace ogsgg {

/** The path to dlopen for a module file name: $OGSGG_MODULE_DIR/file, else the folder of the object
 *  that holds this code (a module finds its siblings), else <executable>/../<libdir>/ogsgg (an
 *  installed prefix), else the folders dlopen searches (LD_LIBRARY_PATH, the executable's run path:
 *  an installed consumer's), else the build tree's lib/ (where CMake puts them), else the bare name. */
std::string modulePath(const std::string& file);

/** The folder that holds resources/, ontologies/ and sample_data/: $OGSGG_DATA_DIR, else
 *  <executable>/../share/ogsgg when it holds resources/ (an installed prefix), else the source tree
 *  the program was built from. */
std::string dataDir();

/** dataDir() + "/" + relative. */
std::string dataPath(const std::string& relative);

}  // namespace ogsgg
