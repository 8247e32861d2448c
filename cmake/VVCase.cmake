# vv_add_case(<case> COMMAND <exe> [args...] KIND verification|validation|stability
#             TIER quick|full [TIMEOUT s] [THREADS n] [LABELS ...] [KNOWN_DEVIATIONS metric...])
#
# Registers two CTest tests, the OpenGeoSys AddTest / MOOSE spec way:
#   <case>.run    runs the case; it writes ${VV_RESULTS_DIR}/<case>.json and exits 0 when it produced
#                 results (a failed requirement is still a result);
#   <case>.check  reads that JSON and fails unless every metric passed, but for KNOWN_DEVIATIONS:
#                 metrics that miss their requirement for a reason the case README documents (a
#                 model limitation). They stay red in the report; one that starts passing fails the
#                 check, so the list cannot outlive the deviation, and one that moves from its
#                 accepted value (data/baseline/baseline.json) beyond the audit's tolerance fails
#                 too, so a miss cannot grow unseen.
# THREADS (default 1) is the run's OpenMP thread count and the cores it reserves (CTest PROCESSORS),
# so `ctest -j N` never puts more threads than cores on the machine: OpenMP threads spinning at a
# barrier while another case holds their core cost more than they save.
# The run sets up the fixture `vv_results`, whose cleanup is the report, so any ctest selection
# renders the report from exactly the results it produced.
function(vv_add_case name)
  cmake_parse_arguments(C "" "KIND;TIER;TIMEOUT;THREADS" "COMMAND;LABELS;KNOWN_DEVIATIONS" ${ARGN})
  if(NOT C_COMMAND OR NOT C_KIND OR NOT C_TIER)
    message(FATAL_ERROR "vv_add_case(${name}): COMMAND, KIND and TIER are required")
  endif()
  if(NOT C_TIMEOUT)
    set(C_TIMEOUT 1500)
  endif()
  if(NOT C_THREADS)
    set(C_THREADS 1)
  endif()
  # The sanitized tree (CMakeLists.txt, VV_SANITIZE) runs the cases 7-10x slower (measured:
  # block_stack ~30 s plain, over 900 s sanitized on a shared machine): its limits scale with it.
  if(VV_SANITIZE)
    math(EXPR C_TIMEOUT "${C_TIMEOUT} * 10")
  endif()
  set(labels ${C_KIND} ${C_TIER} ${C_LABELS})
  add_test(NAME ${name}.run COMMAND ${C_COMMAND} --case ${name} --results ${VV_RESULTS_DIR} --tier ${C_TIER}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${name}.run PROPERTIES LABELS "${labels}" TIMEOUT ${C_TIMEOUT}
                       FIXTURES_SETUP "vv_results;${name}_results" PROCESSORS ${C_THREADS}
                       ENVIRONMENT "OMP_NUM_THREADS=${C_THREADS}")
  set(known)
  foreach(m IN LISTS C_KNOWN_DEVIATIONS)
    list(APPEND known --known-deviation "${m}")
  endforeach()
  # Pinned to the accepted values only in the release tree: the baseline is GCC -O3's, and the
  # sanitized clang tree's round-off would move the chaotic known deviations (the wall's run-out).
  set(pin)
  if(NOT VV_SANITIZE)
    set(pin --baseline ${PROJECT_SOURCE_DIR}/data/baseline/baseline.json)
  endif()
  add_test(NAME ${name}.check COMMAND vv_check ${VV_RESULTS_DIR}/${name}.json ${pin} ${known})
  set_tests_properties(${name}.check PROPERTIES LABELS "${labels}" FIXTURES_REQUIRED ${name}_results)
endfunction()

# vv_add_case_dirs(): every folder below the calling CMakeLists.txt that holds a CMakeLists.txt is
# a case (verification/, validation/), so adding a case needs no edit of its parent.
function(vv_add_case_dirs)
  file(GLOB case_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  foreach(d IN LISTS case_dirs)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
      add_subdirectory(${d})
    endif()
  endforeach()
endfunction()

# vv_add_unit(<target> <sources...> [LABELS extra...]): a GoogleTest executable, labelled unit +
# quick (+ the extra labels).
function(vv_add_unit target)
  cmake_parse_arguments(U "" "" "LABELS" ${ARGN})
  add_executable(${target} ${U_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE sphcore GTest::gtest_main vv_warnings)
  # gtest_add_tests (not discover): its list can carry a two-label property, which the discovery
  # script would split into "LABELS unit" and a stray "quick".
  gtest_add_tests(TARGET ${target} SOURCES ${U_UNPARSED_ARGUMENTS} TEST_LIST tests)
  set_tests_properties(${tests} PROPERTIES LABELS "unit;quick;${U_LABELS}")
endfunction()
include(GoogleTest)
