find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(ogsgg_synth
  layout.cpp
  profiles.cpp
  renderer.cpp
  scene_generator.cpp
  world.cpp)
target_link_libraries(ogsgg_synth PUBLIC ogsgg_scene PRIVATE ${OpenCV_LIBS} Threads::Threads)
target_include_directories(ogsgg_synth PRIVATE ${OpenCV_INCLUDE_DIRS})
