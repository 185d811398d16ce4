# The simulator, one layer per folder, lowest first (cmake/SwarmboxLayers.cmake enforces that a
# folder includes only the layers it names):
#   base       errors, counter-based random numbers, text and JSON output
#   geometry   2-D predicates, convex pieces, ray casts, spatial grids
#   scenario   the Scenario model, YAML read/write, overrides, generated layouts
#   recording  what a run leaves behind (plain data, trajectory.csv); render/ reads it
#   physics    the Backend interface, the kinematic backend and box2d/ (the only Box2D user)
#   sensing    the communication graph and the ray sensor
#   run        the step loop (sense, control, act, physics, record), metrics and run outputs
#   sweep      parameter sweeps: plan, workers, results.csv, shards, merge
add_subdirectory(base)
add_subdirectory(geometry)
add_subdirectory(scenario)
add_subdirectory(recording)
add_subdirectory(physics)
add_subdirectory(sensing)
add_subdirectory(run)
add_subdirectory(sweep)
