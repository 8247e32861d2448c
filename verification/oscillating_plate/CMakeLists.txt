add_executable(case_oscillating_plate oscillating_plate.cpp)
target_link_libraries(case_oscillating_plate PRIVATE sphcore vv_warnings)
# Full tier: ~26 min on one core (H/dx = 20 with the corrected gradient is most of it). Known
# deviations (README "Known deviation"): with the corrected gradient and the artificial stress the
# period is 10 % above Euler-Bernoulli at H/dx = 10, and at H/dx = 20 the plate goes unstable at
# its root after 2 periods.
vv_add_case(oscillating_plate COMMAND case_oscillating_plate KIND verification TIER full TIMEOUT 5400
            KNOWN_DEVIATIONS "with artificial stress, corrected gradient [H/dx = 10]: period"
                             "with artificial stress, corrected gradient [H/dx = 20]: period"
                             "with artificial stress, corrected gradient [H/dx = 20]: half periods swung"
                             "with artificial stress, corrected gradient [H/dx = 20]: min pair distance / dx")
