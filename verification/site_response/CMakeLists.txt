add_executable(case_site_response site_response.cpp)
target_link_libraries(case_site_response PRIVATE sphcore GSL::gsl vv_warnings)
vv_add_case(site_response COMMAND case_site_response KIND verification TIER quick TIMEOUT 600)
vv_add_case(site_response_full COMMAND case_site_response KIND verification TIER full TIMEOUT 3600)
