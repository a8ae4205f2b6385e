# The arm tests draw their random joint vectors from the benchmarks' sampler
# (benchmarks/kinematics/arm_samples.hpp), so that both use the same instances.
foreach(unit serial_arm inverse_kinematics damped_least_squares)
  tenon_add_test(tenon_kinematics_${unit}_test SOURCES ${unit}_test.cpp LIBS tenon_kinematics)
  target_include_directories(tenon_kinematics_${unit}_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
endforeach()
