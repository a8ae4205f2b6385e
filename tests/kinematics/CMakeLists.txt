# The arm tests draw their random joint vectors from the benchmarks' sampler
# (benchmarks/kinematics/arm_samples.hpp), so that both use the same instances.
foreach(unit serial_arm inverse_kinematics damped_least_squares)
  tenon_add_test(tenon_kinematics_${unit}_test SOURCES ${unit}_test.cpp LIBS tenon_kinematics)
  target_include_directories(tenon_kinematics_${unit}_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
endforeach()

# The closed form's batched atan2 and acos (kinematics/src/vector_math.hpp, a
# private header), built as the library builds it.
tenon_add_test(tenon_kinematics_vector_math_test SOURCES vector_math_test.cpp LIBS tenon_kinematics)
target_include_directories(tenon_kinematics_vector_math_test PRIVATE ${PROJECT_SOURCE_DIR}/kinematics/src)
target_compile_definitions(tenon_kinematics_vector_math_test PRIVATE
  TENON_KINEMATICS_LIBMVEC=${TENON_KINEMATICS_USES_LIBMVEC})
if(TENON_KINEMATICS_USES_LIBMVEC)
  target_link_libraries(tenon_kinematics_vector_math_test PRIVATE mvec m)
endif()
