add_executable(case_six_block_strength six_block_strength.cpp)
target_link_libraries(case_six_block_strength PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_strength PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Full tier: one coarse six-block run per bisection step (about 8 runs, 1-2 min each on one core).
# Known deviation (README): the model's F is 1.02, above the experiment's F <= 1.
vv_add_case(six_block_strength COMMAND case_six_block_strength --level coarse KIND validation TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS "model F vs experiment (collapse at F <= 1)")
