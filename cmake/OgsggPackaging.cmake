# Debian packages through CPack (cpack -G DEB in a build configured by scripts/build-packages.sh).
# Run-time dependencies of the programs come from dpkg-shlibdeps (the libraries they really link);
# libogsgg-dev and python3-ogsgg add the Debian packages their users build and run with.
set(CPACK_PACKAGE_NAME ogsgg)
set(CPACK_PACKAGE_VENDOR "OG-SGG Studio")
set(CPACK_PACKAGE_CONTACT "OG-SGG Studio developers <ogsgg@localhost>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Ontology-guided scene graph generation for robots")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/ogsgg")
set(CPACK_COMPONENTS_ALL cli studio dev python)

set(CPACK_DEBIAN_CLI_PACKAGE_NAME ogsgg)
set(CPACK_COMPONENT_CLI_DESCRIPTION "OG-SGG command-line tools
 ogsgg reads OWL 2 ontologies (RDF/XML, Turtle), imports, filters, augments and stratifies scene
 graph datasets (Visual Genome's VG-SGG, og-sgg JSON, TERESA), runs and trains scene graph networks,
 prunes their output with the ontology's axioms and reports R@K, mR@K and zR@K. Ships the
 embedded model, the WordNet vectors, the TERESA ontology and sample data.")
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
# Without OpenBLAS, Debian's LibTorch (ogsgg train) falls back to the reference BLAS, ~10x slower (NOTES.md).
set(CPACK_DEBIAN_CLI_PACKAGE_RECOMMENDS "libopenblas0-pthread, wordnet-base")

set(CPACK_DEBIAN_STUDIO_PACKAGE_NAME ogsgg-studio)
set(CPACK_COMPONENT_STUDIO_DESCRIPTION "OG-SGG Studio, the desktop app
 Draw boxes and triplets on robot images, validated live against an OWL ontology; run the embedded
 scene graph network and compare its graph with the ontology-pruned one; review detector proposals.")
set(CPACK_DEBIAN_STUDIO_PACKAGE_DEPENDS "ogsgg (= ${PROJECT_VERSION}), libqt6svg6")  # the SVG image plugin (the icon)
set(CPACK_DEBIAN_STUDIO_PACKAGE_SECTION graphics)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libogsgg-dev)
set(CPACK_COMPONENT_DEV_DESCRIPTION "OG-SGG core libraries and headers (static)
 The headless core (no Qt, no LibTorch) for C++ projects: find_package(OgSgg CONFIG) with targets
 OgSgg::ontology, OgSgg::eval, ... or pkg-config ogsgg.")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "ogsgg (= ${PROJECT_VERSION}), libraptor2-dev, libxml2-dev, libeigen3-dev, nlohmann-json3-dev, libsimdjson-dev, libtomlplusplus-dev, liblzma-dev, libzip-dev, libhdf5-dev, libopencv-dev, libgraphviz-dev, pkg-config")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-ogsgg)
set(CPACK_COMPONENT_PYTHON_DESCRIPTION "OG-SGG for Python
 import ogsgg: ontologies and their constraint tensor as numpy arrays, scene reasoning,
 post-processing and the paper's R@K / mR@K / zR@K, dataset readers and writers.")
if(OGSGG_PYTHON_VERSION)
  # The module is built for one Python minor version (its ABI).
  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)$" _ogsgg_py "${OGSGG_PYTHON_VERSION}")
  set(_ogsgg_py_major ${CMAKE_MATCH_1})
  math(EXPR _ogsgg_next_minor "${CMAKE_MATCH_2}+1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "ogsgg (= ${PROJECT_VERSION}), python3 (>= ${OGSGG_PYTHON_VERSION}), python3 (<< ${_ogsgg_py_major}.${_ogsgg_next_minor}), python3-numpy")
else()
  list(REMOVE_ITEM CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)

include(CPack)
