add_executable(case_oscillating_plate oscillating_plate.cpp)
target_link_libraries(case_oscillating_plate PRIVATE sphcore vv_warnings)
target_compile_definitions(case_oscillating_plate PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Full tier: 60-85 min on two threads (5,042 s measured on a shared machine) (the two H/dx = 20 runs are most of it), so it reserves two
# cores; the timeout allows for a machine twice as slow. No known deviation: the judged runs
# (hourglass control, README) pass.
vv_add_case(oscillating_plate COMMAND case_oscillating_plate KIND verification TIER full THREADS 2 TIMEOUT 10800)
# A case option's bad value: an error naming the option, the value and the range, exit 2, no run.
add_test(NAME cli.case_option_value COMMAND sh -c "$<TARGET_FILE:case_oscillating_plate> --case x --results . \
  --per-thickness ten 2> err_option.txt; rc=$?; cat err_option.txt; test $rc -eq 2 && \
  grep -qF -- \"--per-thickness 'ten': an integer in [2, 100]\" err_option.txt")
set_tests_properties(cli.case_option_value PROPERTIES LABELS "unit;quick")
