# Spatial types (poses, axes, planes, the spatial-relation vocabulary) on
# Eigen, and the robot's kinematics (DH arms, FK, Jacobian, IK).
tenon_add_library(tenon_kinematics SOURCES
  src/spatial.cpp
  src/spatial_relation.cpp
  src/serial_arm.cpp
  src/builtin_arms.cpp
  src/damped_least_squares.cpp
  src/inverse_kinematics.cpp)
target_link_libraries(tenon_kinematics PUBLIC Eigen3::Eigen tenon_core)

# The PUMA-type closed form takes its atan2 and acos two at a time from
# glibc's vector math library (libmvec) where the toolchain has it
# (kinematics/src/vector_math.hpp); elsewhere, or with
# -DTENON_KINEMATICS_LIBMVEC=OFF, from libm one at a time.
option(TENON_KINEMATICS_LIBMVEC "Use glibc's libmvec for the closed-form IK's atan2 and acos" ON)
if(TENON_KINEMATICS_LIBMVEC)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LIBRARIES mvec m)
  check_cxx_source_compiles([=[
#include <emmintrin.h>
extern "C" __m128d _ZGVbN2vv_atan2(__m128d, __m128d);
extern "C" __m128d _ZGVbN2v_acos(__m128d);
int main() {
  const __m128d a = _ZGVbN2vv_atan2(_mm_set1_pd(0.5), _ZGVbN2v_acos(_mm_set1_pd(0.25)));
  return _mm_cvtsd_f64(a) > 0.0 ? 0 : 1;
}]=] TENON_HAVE_LIBMVEC)
  unset(CMAKE_REQUIRED_LIBRARIES)
endif()
if(TENON_KINEMATICS_LIBMVEC AND TENON_HAVE_LIBMVEC)
  set(TENON_KINEMATICS_USES_LIBMVEC 1 CACHE INTERNAL "tenon_kinematics takes atan2 and acos from libmvec")
  target_link_libraries(tenon_kinematics PRIVATE mvec m)
else()
  set(TENON_KINEMATICS_USES_LIBMVEC 0 CACHE INTERNAL "tenon_kinematics takes atan2 and acos from libmvec")
endif()
target_compile_definitions(tenon_kinematics PRIVATE TENON_KINEMATICS_LIBMVEC=${TENON_KINEMATICS_USES_LIBMVEC})
