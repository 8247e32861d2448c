add_executable(case_wall_push wall_push.cpp)
target_link_libraries(case_wall_push PRIVATE sphcore vv_warnings)
target_compile_definitions(case_wall_push PRIVATE SPH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# ~4 min a contact model on one core (stiff aluminium contacts: ~3e6 sub-steps a simulated second).
# Known deviations (README), red in the report: on the paper's particle rows the stack rocks from
# the release and its upper courses turn before the base slides.
vv_add_case(wall_push COMMAND case_wall_push KIND verification TIER full TIMEOUT 3600
            KNOWN_DEVIATIONS "push at the onset of sliding [particles]" "interface that first moved 1e-5 m (0 = base) [particles]")
