# The plumbing every layer shares, with no project dependencies: errors, counter-based random
# numbers, number text, JSON and CSV text, shell quoting, and the one atomic file writer.
swarmbox_layer(base FOLDER sim/base
  SOURCES atomic_file.cpp csv.cpp json.cpp number_text.cpp shell_quote.cpp)
