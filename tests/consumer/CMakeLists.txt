# A project outside OG-SGG that links its installed core (scripts/test-install.sh builds it against a
# temporary prefix): find_package(OgSgg CONFIG), the ontology and evaluation libraries, and image reading.
cmake_minimum_required(VERSION 3.25)
project(ogsgg_consumer LANGUAGES CXX)
find_package(OgSgg 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE OgSgg::ontology OgSgg::eval OgSgg::image)
