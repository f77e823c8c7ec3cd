# Dependency rules of ../shared/design/ARCHITECTURE.md, checked by grepping includes:
#   cmake -DSOURCE_DIR=<repo> -P tests/layering_test.cmake
# A rule is (folder, forbidden regular expression, why).
set(rules
  "engine|#include [<\"](sweep|tools)/|engine never includes sweep/ or tools/"
  "engine|#include [<\"](tbb|hdf5|H5|CLI)|threads, HDF5 and the command line live outside engine/"
  "engine/common|#include [<\"]nlohmann|only engine/config sees JSON"
  "engine/geometry|#include [<\"](nlohmann|engine/(flow|loads|dynamics|trajectory|clearance|config)/)|geometry includes only common"
  "engine/flow|#include [<\"](nlohmann|engine/(loads|dynamics|trajectory|clearance|config)/)|flow never includes loads/ or config/"
  "engine/dynamics|#include [<\"](nlohmann|engine/(flow|loads|trajectory|clearance|config)/)|dynamics depends on common only"
  "engine/loads|#include [<\"](nlohmann|engine/(trajectory|clearance|config)/)|loads sits below trajectory"
  "engine/clearance|#include [<\"](nlohmann|engine/(flow|loads|dynamics|trajectory|config)/)|clearance depends on geometry only"
  "engine|(std::cout|std::cerr|printf\\(|[^_a-z]exit\\()|physics code neither prints nor exits"
)
set(violations 0)
foreach(rule IN LISTS rules)
  string(REPLACE "|" ";" parts "${rule}")
  list(GET parts 0 folder)
  list(LENGTH parts n)
  math(EXPR last "${n} - 1")
  list(GET parts ${last} why)
  # The pattern itself may contain '|': everything between the first and the last field.
  math(EXPR pattern_end "${last} - 1")
  set(pattern "")
  foreach(i RANGE 1 ${pattern_end})
    list(GET parts ${i} piece)
    if(pattern STREQUAL "")
      set(pattern "${piece}")
    else()
      set(pattern "${pattern}|${piece}")
    endif()
  endforeach()
  file(GLOB_RECURSE files "${SOURCE_DIR}/${folder}/*.hpp" "${SOURCE_DIR}/${folder}/*.cpp")
  foreach(file IN LISTS files)
    file(STRINGS "${file}" lines REGEX "${pattern}")
    foreach(line IN LISTS lines)
      string(STRIP "${line}" line)
      if(line MATCHES "^//")
        continue()
      endif()
      file(RELATIVE_PATH relative "${SOURCE_DIR}" "${file}")
      message(SEND_ERROR "${relative}: \"${line}\": ${why}")
      math(EXPR violations "${violations} + 1")
    endforeach()
  endforeach()
endforeach()
if(violations GREATER 0)
  message(FATAL_ERROR "${violations} layering violation(s)")
endif()
message(STATUS "layering rules hold")
