add_executable(case_hertz_contact hertz_contact.cpp)
target_link_libraries(case_hertz_contact PRIVATE sphcore vv_warnings)
target_compile_definitions(case_hertz_contact PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
vv_add_case(hertz_contact COMMAND case_hertz_contact KIND verification TIER quick TIMEOUT 300)
