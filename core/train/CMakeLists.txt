# LibTorch training: built when Torch is found (Debian's libtorch-dev). The trainer only: the paper's
# experiment, which also generates and prepares datasets, is core/experiment, above this.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(ogsgg_train checkpoint.cpp distributed.cpp loss_curve.cpp trainer.cpp)
target_link_libraries(ogsgg_train PUBLIC ogsgg_model ogsgg_scene PRIVATE ${TORCH_LIBRARIES} ogsgg_image ogsgg_util opencv_core opencv_imgproc)
target_include_directories(ogsgg_train PRIVATE ${OpenCV_INCLUDE_DIRS})
set_source_files_properties(trainer.cpp distributed.cpp PROPERTIES COMPILE_OPTIONS "-Wno-shadow;-Wno-old-style-cast;-Wno-pedantic;-Wno-unused-parameter")
# NCCL for distributed training on GPUs, when this LibTorch is a CUDA build (Debian's is not).
if(TORCH_CUDA_LIBRARIES)
  target_compile_definitions(ogsgg_train PRIVATE OGSGG_WITH_NCCL)
endif()
