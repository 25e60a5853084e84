#pragma once
// prefetch: asks for the cache line holding p, without waiting for it. A hint only: it
// reads nothing and changes nothing, so any address may be given, even a stale one.
namespace meshswap::swap {

inline void prefetch(const void* p) { __builtin_prefetch(p); }

}  // namespace meshswap::swap
