find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(ogsgg_synth
  layout.cpp
  profiles.cpp
  renderer.cpp
  scene_generator.cpp
  vg_annotation.cpp
  vg_details.cpp
  world.cpp)
target_link_libraries(ogsgg_synth PUBLIC ogsgg_scene PRIVATE ogsgg_image opencv_core opencv_imgproc Threads::Threads)
target_include_directories(ogsgg_synth PRIVATE ${OpenCV_INCLUDE_DIRS})
