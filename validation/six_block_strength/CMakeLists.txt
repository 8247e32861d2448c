add_executable(case_six_block_strength six_block_strength.cpp)
target_link_libraries(case_six_block_strength PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_strength PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Full tier: one coarse six-block run per bisection step (about 6-8 runs, 0.5-3 min each on one core).
# Known deviations (README "Result"): the model's F = 1.008 is above the experiment's F <= 1 and
# below the battered-back wedge's 1.019; the two walls just past the limit still move at the 6 s cap.
vv_add_case(six_block_strength COMMAND case_six_block_strength --level coarse KIND validation TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS "model F vs experiment (collapse at F <= 1)"
                             "model F within the limit-equilibrium range: above its smallest"
                             "bisection runs that reached rest before the cap (fraction)")
