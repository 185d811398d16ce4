# tests of sim/, one folder per layer. paper_scenarios.hpp builds the paper's initial conditions
# in code for the law and backend tests.
add_subdirectory(base)
add_subdirectory(geometry)
add_subdirectory(scenario)
add_subdirectory(recording)
add_subdirectory(physics)
add_subdirectory(sensing)
add_subdirectory(run)
add_subdirectory(sweep)
