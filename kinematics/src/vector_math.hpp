#pragma once
// atan2 and acos of several arguments at once, for the closed-form inverse
// kinematics: glibc's vector math library (libmvec, x86-64, glibc 2.35 and
// later), two doubles a call through the x86-64 vector function ABI's SSE
// entry points, when the build found it (TENON_KINEMATICS_LIBMVEC); else the
// scalar functions one by one.
//
// Accuracy: libm's atan2 and acos are within 1 ulp of the exact value (the
// reference: long double atan2l / acosl rounded to double), libmvec's within
// 2 ulp, measured on 2^20 arguments uniform in [-1, 1] (and 2^20 pairs for
// atan2): about a third of the results differ from libm's in the last bit or
// two. Lanes are independent: a result depends on its own arguments only.

#include <cmath>

#if TENON_KINEMATICS_LIBMVEC
#include <emmintrin.h>
extern "C" __m128d _ZGVbN2vv_atan2(__m128d y, __m128d x);  // NOLINT: the vector ABI's name of atan2, 2 lanes
extern "C" __m128d _ZGVbN2v_acos(__m128d x);                // NOLINT: the vector ABI's name of acos, 2 lanes
#endif

namespace tenon::kinematics::detail {

/// out[i] = atan2(y[i], x[i]) for i < n.
inline void Atan2Many(const double* y, const double* x, double* out, int n) {
#if TENON_KINEMATICS_LIBMVEC
  int i = 0;
  for (; i + 1 < n; i += 2) _mm_storeu_pd(out + i, _ZGVbN2vv_atan2(_mm_loadu_pd(y + i), _mm_loadu_pd(x + i)));
  // An odd last one in the low lane, atan2(0, 1) in the other: the same
  // function for every argument, whatever the count.
  if (i < n) out[i] = _mm_cvtsd_f64(_ZGVbN2vv_atan2(_mm_set_pd(0.0, y[i]), _mm_set_pd(1.0, x[i])));
#else
  for (int i = 0; i < n; ++i) out[i] = std::atan2(y[i], x[i]);
#endif
}

/// out[i] = acos(c[i]) for i < n, each c[i] in [-1, 1].
inline void AcosMany(const double* c, double* out, int n) {
#if TENON_KINEMATICS_LIBMVEC
  int i = 0;
  for (; i + 1 < n; i += 2) _mm_storeu_pd(out + i, _ZGVbN2v_acos(_mm_loadu_pd(c + i)));
  if (i < n) out[i] = _mm_cvtsd_f64(_ZGVbN2v_acos(_mm_set_pd(1.0, c[i])));
#else
  for (int i = 0; i < n; ++i) out[i] = std::acos(c[i]);
#endif
}

}  // namespace tenon::kinematics::detail
