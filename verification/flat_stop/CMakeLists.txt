add_executable(case_flat_stop flat_stop.cpp)
target_link_libraries(case_flat_stop PRIVATE sphcore vv_warnings)
target_compile_definitions(case_flat_stop PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(case_flat_stop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
# Known deviations (README): the paper's particle rows make the base a washboard; the stiff block
# hops and tips on it, so the particle model misses all three requirements (red in the report).
vv_add_case(flat_stop COMMAND case_flat_stop KIND verification TIER quick TIMEOUT 900
            KNOWN_DEVIATIONS "max stopping distance rel. error [particles]" "max lift off the base [particles]"
                             "max rotation [particles]")
