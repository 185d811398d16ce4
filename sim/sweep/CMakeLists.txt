# Parameter sweeps: plan, workers, results.csv, resume, shards and merge.
swarmbox_layer(sweep FOLDER sim/sweep
  SOURCES sweep.cpp sweep_plan.cpp sweep_results.cpp sweep_runner.cpp sweep_summary.cpp
  LAYERS run scenario base PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
