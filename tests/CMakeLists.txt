find_package(GTest REQUIRED)
include(GoogleTest)

# Support shared by the layers' tests (the allocation counter).
add_subdirectory(support)

# The layers' tests, each when its folder exists.
foreach(dir otg control sim)
  if(dir STREQUAL "sim" AND NOT STEADY_BUILD_SIM)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(apps)

# The oracle (label "oracle"): every file of ${STEADY_SHARED_DIR}/oracle through
# `steady-otg batch` and verify_otg.py; without ../shared, the subset in data/oracle-subset,
# checked by our own steady_otg_check when it exists. tests/otg/oracle_check.sh says which.
set(oracle_args --steady-otg $<TARGET_FILE:steady-otg> --shared ${STEADY_SHARED_DIR}
    --subset ${CMAKE_CURRENT_SOURCE_DIR}/data/oracle-subset)
if(TARGET steady_otg_check)
  list(APPEND oracle_args --checker $<TARGET_FILE:steady_otg_check>)
endif()
if(EXISTS ${STEADY_SHARED_DIR}/tools/verify_otg.py)
  file(GLOB oracle_files ${STEADY_SHARED_DIR}/oracle/*.jsonl.gz)
else()
  file(GLOB oracle_files ${CMAKE_CURRENT_SOURCE_DIR}/data/oracle-subset/*.jsonl.gz)
endif()
foreach(file IN LISTS oracle_files)
  get_filename_component(name ${file} NAME)
  string(REPLACE ".jsonl.gz" "" name ${name})
  add_test(NAME oracle.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/otg/oracle_check.sh ${oracle_args} ${file})
  set_tests_properties(oracle.${name} PROPERTIES LABELS oracle TIMEOUT 1200)
endforeach()

# Position limits: the independent optimality check (a linear program finds no clearly shorter
# motion inside the limits; tests/otg/poslim_lp_check.py). Needs python3-scipy.
execute_process(COMMAND /usr/bin/python3 -c "import scipy.optimize"
                RESULT_VARIABLE steady_have_scipy OUTPUT_QUIET ERROR_QUIET)
if(steady_have_scipy EQUAL 0)
  add_test(NAME otg.poslim_lp_check
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/otg/poslim_lp_check.py
                   --otg $<TARGET_FILE:steady-otg> --count 20 --seed 1)
  set_tests_properties(otg.poslim_lp_check PROPERTIES LABELS "otg;property" TIMEOUT 600)
endif()
