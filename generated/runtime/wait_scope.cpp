#include "runtime/wait_scope.hpp"

#include "runtime/api_error.hpp"

namespace meshswap::glue {
namespace {

thread_local kj::WaitScope* active_fiber_scope = nullptr;
thread_local bool inside_direct_call = false;

}  // namespace

kj::WaitScope& current_wait_scope(kj::WaitScope& own) {
  return active_fiber_scope != nullptr ? *active_fiber_scope : own;
}

bool serving_directly() { return inside_direct_call && active_fiber_scope == nullptr; }

FiberScope::FiberScope(kj::WaitScope& scope) { active_fiber_scope = &scope; }

FiberScope::~FiberScope() { active_fiber_scope = nullptr; }

DirectCallScope::DirectCallScope() : outer_(inside_direct_call) { inside_direct_call = true; }

DirectCallScope::~DirectCallScope() { inside_direct_call = outer_; }

SuspendedFiberScope::SuspendedFiberScope() : suspended_(active_fiber_scope) {
  active_fiber_scope = nullptr;
}

SuspendedFiberScope::~SuspendedFiberScope() { active_fiber_scope = suspended_; }

void require_wait_possible() {
  if (serving_directly()) {
    throw ApiError(ErrorCode::not_supported,
                   "cannot call through a stub from inside a skeleton call served directly "
                   "(only skeletons of interfaces that receive capabilities serve calls on "
                   "fibers, where waiting is allowed)");
  }
}

}  // namespace meshswap::glue
