// Whether this translation unit is compiled with AddressSanitizer or ThreadSanitizer
// (GRASPSIM_SANITIZE, GRASPSIM_FUZZ; cmake/sanitizers.cmake): gcc defines __SANITIZE_*__, clang
// answers __has_feature. Code whose limits cannot hold under a sanitizer asks this, and says so.
// GRASPSIM_ADDRESS_SANITIZED / GRASPSIM_THREAD_SANITIZED are defined (as 1) for the preprocessor.
#pragma once

namespace graspsim {

#if defined(__SANITIZE_ADDRESS__)
#define GRASPSIM_ADDRESS_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GRASPSIM_ADDRESS_SANITIZED 1
#endif
#endif

#if defined(__SANITIZE_THREAD__)
#define GRASPSIM_THREAD_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define GRASPSIM_THREAD_SANITIZED 1
#endif
#endif

#if defined(GRASPSIM_ADDRESS_SANITIZED) || defined(GRASPSIM_THREAD_SANITIZED)
constexpr bool kSanitizedBuild = true;
#else
constexpr bool kSanitizedBuild = false;
#endif

}  // namespace graspsim
