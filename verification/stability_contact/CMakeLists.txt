add_executable(case_stability_contact stability_contact.cpp)
target_link_libraries(case_stability_contact PRIVATE sphcore vv_warnings)
foreach(which stiff_stack fast_impact)
  vv_add_case(stability_${which} COMMAND case_stability_contact --which ${which} KIND stability TIER quick TIMEOUT 600)
endforeach()
vv_add_case(stability_tensile_instability COMMAND case_stability_contact --which tensile_instability
            KIND stability TIER quick TIMEOUT 600)
vv_add_case(stability_stiff_stack_full COMMAND case_stability_contact --which stiff_stack KIND stability TIER full)
