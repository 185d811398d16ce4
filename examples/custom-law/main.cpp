// my-swarmbox: `swarmbox` with one more law. Register first, then hand over the command line:
// run, check, render, sweep and list all see the law table with `pursuit` in it.
#include <app/swarmbox.hpp>

void register_pursuit();  // pursuit.cpp

int main(int argc, char** argv) {
  register_pursuit();
  return swarmbox::main(argc, argv);
}
