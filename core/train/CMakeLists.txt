# LibTorch training: built when Torch is found (Debian's libtorch-dev).
add_library(ogsgg_train trainer.cpp)
target_link_libraries(ogsgg_train PUBLIC ogsgg_model PRIVATE ${TORCH_LIBRARIES})
target_compile_options(ogsgg_train PRIVATE -Wno-shadow -Wno-old-style-cast -Wno-pedantic -Wno-unused-parameter)
