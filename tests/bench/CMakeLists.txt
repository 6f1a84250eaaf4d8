find_package(benchmark REQUIRED)
add_executable(bench_ontology ontology_bench.cpp generated_ontology.cpp)
target_link_libraries(bench_ontology PRIVATE ogsgg_defaults ogsgg_ontology benchmark::benchmark)
target_compile_definitions(bench_ontology PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_dataset dataset_bench.cpp vg_like.cpp)
target_link_libraries(bench_dataset PRIVATE ogsgg_defaults ogsgg_pipeline benchmark::benchmark)
target_compile_definitions(bench_dataset PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_detect detect_bench.cpp)
target_link_libraries(bench_detect PRIVATE ogsgg_defaults ogsgg_detect ogsgg_test_networks benchmark::benchmark)
target_compile_definitions(bench_detect PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_curate curate_bench.cpp)
target_link_libraries(bench_curate PRIVATE ogsgg_defaults ogsgg_curate ogsgg_inspect ogsgg_synth benchmark::benchmark)
target_compile_definitions(bench_curate PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_eval eval_bench.cpp)
target_link_libraries(bench_eval PRIVATE ogsgg_defaults ogsgg_eval benchmark::benchmark)
target_compile_definitions(bench_eval PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(OGSGG_WITH_TORCH)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_executable(bench_model model_bench.cpp)
  find_package(OpenCV REQUIRED COMPONENTS core)
  target_link_libraries(bench_model PRIVATE ogsgg_defaults ogsgg_train benchmark::benchmark Eigen3::Eigen opencv_core)
  target_include_directories(bench_model PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(bench_model PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(OGSGG_BUILD_GUI)
  add_executable(bench_studio studio_bench.cpp)
  target_link_libraries(bench_studio PRIVATE ogsgg_defaults ogsgg_widgets ogsgg_test_networks benchmark::benchmark)
  target_compile_definitions(bench_studio PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

add_executable(bench_generate_ontology generate_ontology_main.cpp generated_ontology.cpp)
target_link_libraries(bench_generate_ontology PRIVATE ogsgg_defaults ogsgg_util)
