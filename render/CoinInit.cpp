#include "render/CoinInit.h"

#include <Inventor/SoDB.h>

namespace evograsp::render {

void initCoin() {
  // The loader in core may have initialised Coin already; SoDB::init is not free to repeat.
  if (!SoDB::isInitialized()) SoDB::init();
}

}  // namespace evograsp::render
