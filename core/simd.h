// Four doubles at once, on GCC vector types: AVX2 registers in the
// x86-64-v3 clones of the hot kernels, pairs of SSE2 registers in the
// baseline ones (core/target.h). Masks are vectors of 0 or -1.
//
// The helpers below have scalar twins (double, bool) so that one template
// serves both (core/fastmath.h's angleOf).
//
// Every function taking or returning these types must be inlined
// (always_inline, also in debug builds): the hot kernels are compiled twice,
// for baseline x86-64 and for AVX2 (core/target.h), and the two pass 32-byte
// vectors differently. An out-of-line call between them would read garbage
// (found by the debug build's tests).
#pragma once

namespace isolux {

using v4d = double __attribute__((vector_size(32)));
using v4m = long __attribute__((vector_size(32)));  // what comparing two v4d gives

// x in every lane (or x itself).
template <class T>
T broadcast(double x);
template <>
[[gnu::always_inline]] inline double broadcast<double>(double x) {
  return x;
}
template <>
[[gnu::always_inline]] inline v4d broadcast<v4d>(double x) {
  return v4d{x, x, x, x};
}

// m ? a : b, lane by lane.
[[gnu::always_inline]] inline double pick(bool m, double a, double b) {
  return m ? a : b;
}
[[gnu::always_inline]] inline v4d pick(v4m m, v4d a, v4d b) {
  return m ? a : b;
}

// Mask logic.
[[gnu::always_inline]] inline bool maskAnd(bool a, bool b) {
  return a && b;
}
[[gnu::always_inline]] inline v4m maskAnd(v4m a, v4m b) {
  return a & b;
}
[[gnu::always_inline]] inline bool maskNot(bool a) {
  return !a;
}
[[gnu::always_inline]] inline v4m maskNot(v4m a) {
  return ~a;
}

}  // namespace isolux
