#pragma once

namespace evograsp::render {

// Initialises Coin's database once per process; safe to call from every entry point that makes
// nodes. Must run on the thread that will own the scene graphs.
void initCoin();

}  // namespace evograsp::render
