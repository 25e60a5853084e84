#include "runtime/serve.hpp"

namespace meshswap::glue {

const kj::FiberPool& serving_fibers() {
  static const kj::FiberPool pool(kServingFiberStack);
  return pool;
}

}  // namespace meshswap::glue
