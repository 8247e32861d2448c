add_executable(case_block_stack block_stack.cpp)
target_link_libraries(case_block_stack PRIVATE sphcore vv_warnings)
target_compile_definitions(case_block_stack PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(case_block_stack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
# Known deviations (README): at 0.9 of the tipping limit the stack, dropped onto unloaded contacts,
# falls (particle model at both stiffnesses, surface model at 6.9 GPa) or still rocks at 5.5 Hz at
# the end of the window (surface, 69 GPa): the contacts' dashpots damp a slow rocking mode only as
# zeta omega^2 / omega_c.
set(stack_deviations "stands, set-back 0.90, E 69 GPa [particles]" "stands, set-back 0.90, E 6.9 GPa [particles]"
                     "stands, set-back 0.90, E 6.9 GPa [surface]"
                     "max block displacement at rest, set-back 0.90, E 69 GPa [surface]")
vv_add_case(block_stack COMMAND case_block_stack KIND verification TIER quick TIMEOUT 1200
            KNOWN_DEVIATIONS ${stack_deviations})
# Full tier: set-backs 0.25 and 0.75 too; at 0.75 the particle model falls and the surface model
# still rings (README).
vv_add_case(block_stack_full COMMAND case_block_stack KIND verification TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS ${stack_deviations} "stands, set-back 0.75, E 69 GPa [particles]"
                             "stands, set-back 0.75, E 6.9 GPa [particles]"
                             "max block displacement at rest, set-back 0.75, E 69 GPa [surface]"
                             "max block displacement at rest, set-back 0.75, E 6.9 GPa [surface]")
