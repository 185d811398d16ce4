// The renderer could not produce an image (no font, no GL context, unwritable file). It is a
// RuntimeFailure, so main() turns it into exit code 1; bad options are InputError (exit 2).
#pragma once

#include "sim/base/errors.hpp"

namespace swarmbox::render {

class RenderError : public RuntimeFailure {
 public:
  using RuntimeFailure::RuntimeFailure;
};

}  // namespace swarmbox::render
