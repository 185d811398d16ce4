# The plumbing every layer shares, with no project dependencies: errors, counter-based random
# numbers, number text, JSON and CSV text, shell quoting, the one atomic file writer, and the
# worker pool a run splits its stages over.
swarmbox_layer(base FOLDER sim/base
  SOURCES atomic_file.cpp closest_name.cpp csv.cpp folder_lock.cpp folder_name.cpp json.cpp worker_pool.cpp message_text.cpp number_text.cpp shell_quote.cpp
  PRIVATE Threads::Threads)
