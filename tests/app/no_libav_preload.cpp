// Test-only LD_PRELOAD shim: dlopen fails for the video encoder's libraries (libavutil,
// libavcodec, libavformat, libswscale), as on a machine without them, and passes every other
// name to the real dlopen. tests/app/no_libav_test.sh runs swarmbox with it.
#include <dlfcn.h>

#include <cstring>

extern "C" void* dlopen(const char* file, int mode) {
  using Dlopen = void* (*)(const char*, int);
  static const Dlopen real_dlopen = reinterpret_cast<Dlopen>(dlsym(RTLD_NEXT, "dlopen"));
  if (file != nullptr &&
      (std::strncmp(file, "libav", 5) == 0 || std::strncmp(file, "libsw", 5) == 0))
    return nullptr;
  return real_dlopen(file, mode);
}
