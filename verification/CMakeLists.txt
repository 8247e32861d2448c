add_executable(vv_check common/check_results.cpp)
target_link_libraries(vv_check PRIVATE vv_reportlib nlohmann_json::nlohmann_json vv_warnings)  # the audit rule

# Every case folder with a CMakeLists.txt is a case; adding one needs no edit here.
vv_add_case_dirs()
# vv_check's own behaviour on a known deviation (check_data/): at its accepted value it passes; moved
# beyond the audit's tolerance (0.15 -> 0.66, a Coulomb cap x1.1 did that to the sliding block's
# distance error) it fails.
set(check_data ${CMAKE_CURRENT_SOURCE_DIR}/common/check_data)
add_test(NAME vv_check.known_deviation_at_accepted_value COMMAND vv_check ${check_data}/accepted.json
         --baseline ${check_data}/baseline.json --known-deviation "distance error")
add_test(NAME vv_check.known_deviation_moved_fails COMMAND vv_check ${check_data}/moved.json
         --baseline ${check_data}/baseline.json --known-deviation "distance error")
set_tests_properties(vv_check.known_deviation_at_accepted_value PROPERTIES LABELS "unit;quick"
                     PASS_REGULAR_EXPRESSION "pinned: passed")
set_tests_properties(vv_check.known_deviation_moved_fails PROPERTIES LABELS "unit;quick"
                     PASS_REGULAR_EXPRESSION "FAIL known deviation distance error moved from its accepted value 0.15 to 0.66")
# A case program's own command line: --help prints the usage (exit 0); a missing --case/--results or
# a --cfl out of (0, 2] is a usage error (exit 2), never an uncaught exception.
add_test(NAME cli.case_usage COMMAND sh -c "$<TARGET_FILE:case_mms> --help | grep -q 'usage:' && \
  { $<TARGET_FILE:case_mms> 2> err_usage.txt; rc=$?; cat err_usage.txt; test $rc -eq 2; } && \
  grep -q -- '--case NAME and --results DIR are required' err_usage.txt && \
  { $<TARGET_FILE:case_mms> --case x --results . --cfl 5 2> err_cfl.txt; rc=$?; cat err_cfl.txt; test $rc -eq 2; } && \
  grep -q 'a number in (0, 2]' err_cfl.txt")
set_tests_properties(cli.case_usage PROPERTIES LABELS "unit;quick")
