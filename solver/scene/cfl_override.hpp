#pragma once
// A process-wide replacement of every scene's time.cfl, for studies of the time step: a case
// program's --cfl (io/results.hpp) sets it, parse_scene applies it. 0, the default, leaves the
// scenes' own values. Free of the solver's headers, so the results writer can link it alone.
namespace sph {
double& cfl_override();
}
