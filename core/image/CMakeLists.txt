# Image files: ogsgg_image (static, OpenCV core only) loads libogsgg_imagecodecs.so, the one
# place that links imgcodecs, on first use (see image_codecs.h for why).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
add_library(ogsgg_image image_codecs.cpp)
target_link_libraries(ogsgg_image PUBLIC ogsgg_util opencv_core PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(ogsgg_image SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})

add_library(ogsgg_imagecodecs MODULE image_codecs_module.cpp)
target_link_libraries(ogsgg_imagecodecs PRIVATE ogsgg_defaults opencv_core opencv_imgcodecs)
target_include_directories(ogsgg_imagecodecs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(ogsgg_imagecodecs PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${OGSGG_MODULE_DIR}"
                                                   CXX_VISIBILITY_PRESET hidden)
# Whoever links ogsgg_image needs the module built.
add_dependencies(ogsgg_image ogsgg_imagecodecs)
