find_package(benchmark REQUIRED)
add_executable(bench_ontology ontology_bench.cpp generated_ontology.cpp)
target_link_libraries(bench_ontology PRIVATE ogsgg_defaults ogsgg_ontology benchmark::benchmark)
target_compile_definitions(bench_ontology PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_dataset dataset_bench.cpp vg_like.cpp)
target_link_libraries(bench_dataset PRIVATE ogsgg_defaults ogsgg_pipeline benchmark::benchmark)
target_compile_definitions(bench_dataset PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_eval eval_bench.cpp)
target_link_libraries(bench_eval PRIVATE ogsgg_defaults ogsgg_eval benchmark::benchmark)
target_compile_definitions(bench_eval PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(OGSGG_WITH_TORCH)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_executable(bench_model model_bench.cpp)
  target_link_libraries(bench_model PRIVATE ogsgg_defaults ogsgg_train benchmark::benchmark Eigen3::Eigen)
endif()
