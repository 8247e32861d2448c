add_executable(case_active_earth_pressure active_earth_pressure.cpp)
target_link_libraries(case_active_earth_pressure PRIVATE sphcore vv_warnings)
# Known deviations (README "Verdict"), red in the report: the particle contact drags a frictionless
# wall down (apparent delta 13.8 deg), which lowers the smooth wall's thrust to 0.30 H; the stepped
# face receives 26-29 % more thrust than its limit-equilibrium idealisation with both models (the
# cause is not yet measured: README).
function(earth_pressure_deviations level out)
  set(${out} "height of application / H [smooth, particles, ${level}]"
             "active thrust, horizontal [stepped face, rough, particles, ${level}]"
             "active thrust, horizontal [stepped face, rough, surface, ${level}]" PARENT_SCOPE)
endfunction()
earth_pressure_deviations("0.5 cm" quick_deviations)
earth_pressure_deviations("0.25 cm" full_deviations)
vv_add_case(active_earth_pressure COMMAND case_active_earth_pressure KIND verification TIER quick TIMEOUT 1800
            KNOWN_DEVIATIONS ${quick_deviations})
vv_add_case(active_earth_pressure_full COMMAND case_active_earth_pressure KIND verification TIER full TIMEOUT 7200
            KNOWN_DEVIATIONS ${full_deviations})
