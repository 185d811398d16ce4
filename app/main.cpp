// The swarmbox executable: the command line of app/cli.cpp with the paper's laws only.
#include "app/swarmbox.hpp"

int main(int argc, char** argv) {
  return swarmbox::main(argc, argv);
}
