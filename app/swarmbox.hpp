// The swarmbox command line as a library function, for programs built on the installed library
// (docs/cpp-law.md): a program registers its own laws with register_law() and then hands its
// command line to swarmbox::main, so that `my-swarmbox run|check|render|sweep|list` behaves exactly
// like `swarmbox` with its laws in the law table.
#pragma once

namespace swarmbox {

/// Parses and runs one swarmbox command line (argv[0] is the program name). Returns the exit
/// code: 0 success, 1 runtime failure, 2 bad input (usage or scenario file), 128 + N stopped by
/// signal N. Messages go to stdout/stderr as for the swarmbox executable.
int main(int argc, char** argv);

}  // namespace swarmbox
