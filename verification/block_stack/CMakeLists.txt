add_executable(case_block_stack block_stack.cpp)
target_link_libraries(case_block_stack PRIVATE sphcore vv_warnings)
target_include_directories(case_block_stack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
# Known deviation (README): on the paper's particle rows the stack rocks (2.5e-5 m, 1.8e-4 rad in
# the quick window), red in the report; the surface model holds it to 2e-8 m.
vv_add_case(block_stack COMMAND case_block_stack KIND verification TIER quick TIMEOUT 900
            KNOWN_DEVIATIONS "max block displacement at rest, base s/1.618 [particles]")
vv_add_case(block_stack_full COMMAND case_block_stack --full KIND verification TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS "max block displacement at rest, base s/1.618 [particles]"
                             "max block displacement at rest, base s [particles]")
