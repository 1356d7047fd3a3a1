#pragma once

namespace evograsp::render {

// Routes Coin's offscreen contexts to OSMesa, so that SoOffscreenRenderer works with no X
// display at all. Idempotent. Only for headless executables: OSMesa and a GLX context in one
// process do not mix (see the stack notes on link order).
void installOsMesaOffscreen();

}  // namespace evograsp::render
