add_executable(case_sliding_block sliding_block.cpp)
target_link_libraries(case_sliding_block PRIVATE sphcore vv_warnings)
target_compile_definitions(case_sliding_block PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Known deviations (README "Apparent friction"): the particle surfaces slide with mu_app = 0.635,
# not the 0.60 set, so the distance and stopping-distance requirements miss; reported in red.
set(sliding_deviations "max distance rel. error, tan(theta) - mu >= 0.1" "stopping distance rel. error")
vv_add_case(sliding_block COMMAND case_sliding_block KIND verification TIER quick TIMEOUT 400
            KNOWN_DEVIATIONS ${sliding_deviations})
vv_add_case(sliding_block_full COMMAND case_sliding_block KIND verification TIER full
            KNOWN_DEVIATIONS ${sliding_deviations})
