# LibTorch training: built when Torch is found (Debian's libtorch-dev).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(ogsgg_train experiment.cpp loss_curve.cpp trainer.cpp)
target_link_libraries(ogsgg_train PUBLIC ogsgg_model ogsgg_pipeline ogsgg_synth ogsgg_eval PRIVATE ${TORCH_LIBRARIES} ogsgg_image opencv_core opencv_imgproc PkgConfig::GVC nlohmann_json::nlohmann_json)
target_include_directories(ogsgg_train PRIVATE ${OpenCV_INCLUDE_DIRS})
set_source_files_properties(trainer.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-old-style-cast;-Wno-pedantic;-Wno-unused-parameter")
