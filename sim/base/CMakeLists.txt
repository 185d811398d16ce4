# The plumbing every layer shares, with no project dependencies: errors, counter-based random
# numbers, number text, JSON and CSV text, shell quoting, and the one atomic file writer.
swarmbox_layer(base FOLDER sim/base
  SOURCES atomic_file.cpp closest_name.cpp csv.cpp folder_lock.cpp folder_name.cpp json.cpp message_text.cpp number_text.cpp shell_quote.cpp)
