# cmake -DHELP2MAN=... -DOGSGG=path/to/ogsgg -DOUT=ogsgg.1 -DVERSION=x.y.z -P OgsggManPage.cmake
# The man page of ogsgg from its own --help (and one section per command from `ogsgg <command> --help`).
set(include_file "${OUT}.include")
set(text "[DESCRIPTION]\nogsgg is the command-line side of OG-SGG Studio: ontology-guided scene graph generation (OG-SGG) for robots.\nIt reads OWL 2 ontologies, imports, filters, augments and stratifies scene graph datasets, runs and trains\nscene graph networks, post-processes their output with the ontology's axioms and reports R@K, mR@K and zR@K.\n")
string(APPEND text "\n[COMMANDS]\n")
execute_process(COMMAND "${OGSGG}" --help OUTPUT_VARIABLE help ERROR_QUIET)
string(REGEX MATCHALL "\n  [a-z]+ " commands "${help}")
foreach(c IN LISTS commands)
  string(STRIP "${c}" c)
  execute_process(COMMAND "${OGSGG}" ${c} --help OUTPUT_VARIABLE sub ERROR_QUIET)
  string(REPLACE "\\" "\\\\" sub "${sub}")
  string(REPLACE "§" "Sec. " sub "${sub}")
  string(APPEND text ".SS ogsgg ${c}\n.nf\n${sub}\n.fi\n")
endforeach()
string(APPEND text "\n[ENVIRONMENT]\n.TP\nOGSGG_IMPORT_PATH\nfolders searched for imported ontologies (owl:imports), before ROS_PACKAGE_PATH.\n.TP\nOGSGG_DATA_DIR, OGSGG_MODULE_DIR\noverride where the shipped data and the command modules are found.\n")
string(APPEND text "\n[SEE ALSO]\nogsgg-studio --help, the desktop app; /usr/share/doc/ogsgg and the project README.\n")
file(WRITE "${include_file}" "${text}")
# help2man writes ASCII: the help's section signs (OG-SGG §3.2) become "Sec." through a wrapper.
set(wrapper "${OUT}.d/ogsgg")  # named ogsgg: help2man takes the page's name from it
file(WRITE "${wrapper}" "#!/bin/sh\n\"${OGSGG}\" \"$@\" | sed 's/\\xc2\\xa7/Sec. /g'\n")
file(CHMOD "${wrapper}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
execute_process(COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --version-string=${VERSION} --name "ontology-guided scene graph generation"
                        --section 1 --include "${include_file}" --output "${OUT}" "${wrapper}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc})")
endif()
file(REMOVE_RECURSE "${OUT}.d")
