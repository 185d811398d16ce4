# Running a scenario: the five-stage step loop, metrics, and the run's output files.
swarmbox_layer(run FOLDER sim/run
  SOURCES simulation.cpp budget.cpp control_stage.cpp neighbour_information.cpp metrics.cpp formation_metrics.cpp output.cpp
  LAYERS sensing physics scenario recording controllers geometry base)
