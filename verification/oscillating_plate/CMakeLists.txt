add_executable(case_oscillating_plate oscillating_plate.cpp)
target_link_libraries(case_oscillating_plate PRIVATE sphcore vv_warnings)
# Full tier: ~63 min on two threads (H/dx = 20 is most of it). Known deviations (README "Known
# deviation"): at H/dx = 10 the period is 9.3 % above Timoshenko's (the discretisation's stiffness
# and the artificial stress's bias, each measured); at H/dx = 20 the period is within 3.7 %, but
# the compressed side's zero-energy zigzag closes a pair below 0.5 dx after 6.4 periods.
vv_add_case(oscillating_plate COMMAND case_oscillating_plate KIND verification TIER full TIMEOUT 5400
            KNOWN_DEVIATIONS "with artificial stress, corrected gradient [H/dx = 10]: period"
                             "with artificial stress, corrected gradient [H/dx = 20]: min pair distance / dx")
# A case option's bad value: an error naming the option, the value and the range, exit 2, no run.
add_test(NAME cli.case_option_value COMMAND sh -c "$<TARGET_FILE:case_oscillating_plate> --case x --results . \
  --per-thickness ten 2> err_option.txt; rc=$?; cat err_option.txt; test $rc -eq 2 && \
  grep -qF -- \"--per-thickness 'ten': an integer in [2, 100]\" err_option.txt")
set_tests_properties(cli.case_option_value PROPERTIES LABELS "unit;quick")
