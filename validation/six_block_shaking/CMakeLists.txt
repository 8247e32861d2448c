# Demonstration (README.md here): the six-block wall under base shaking, coarse level. Full tier:
# two coarse runs of 6.4 and 3.2 s of simulated time, about 10 min on one core.
add_executable(case_six_block_shaking six_block_shaking.cpp)
target_link_libraries(case_six_block_shaking PRIVATE six_block_model vv_warnings)
target_compile_definitions(case_six_block_shaking PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
vv_add_case(six_block_shaking COMMAND case_six_block_shaking KIND validation TIER full TIMEOUT 7200)
