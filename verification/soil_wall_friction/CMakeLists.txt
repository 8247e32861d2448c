add_executable(case_soil_wall_friction soil_wall_friction.cpp)
target_link_libraries(case_soil_wall_friction PRIVATE sphcore vv_warnings)
target_compile_definitions(case_soil_wall_friction PRIVATE SPH_CASE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(case_soil_wall_friction PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
# Known deviations (README "Layers"): a layer of several rows on a fixed base is held more than the
# Coulomb limit allows (the images' shear and viscosity are not capped at tan(phi) N); red in the report.
vv_add_case(soil_wall_friction COMMAND case_soil_wall_friction KIND verification TIER quick TIMEOUT 120
            KNOWN_DEVIATIONS "layer 4 x 40, flat base: centre of mass travel / s_c"
                             "layer 4 x 40, 30 deg base: travel / (a t^2 / 2)")
