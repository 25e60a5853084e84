#pragma once
// Whether this translation unit is built with AddressSanitizer (gcc: __SANITIZE_ADDRESS__;
// clang: __has_feature), whose malloc replaces glibc's and which stops at a mismatched free.
namespace meshswap::swap {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
inline constexpr bool kAddressSanitizer = __has_feature(address_sanitizer);
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace meshswap::swap
