// libswarmbox.so (cmake/SwarmboxInstall.cmake) is every layer linked whole; this file is only
// the one source a CMake shared library needs. It checks that the API header compiles alone.
#include "app/swarmbox.hpp"
