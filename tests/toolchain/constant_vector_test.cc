// The compiler, with the project's flags, must store a constant vector as written. GCC 12
// with AVX-512 (-march=native on an AVX-512 machine) builds a 256- or 512-bit constant
// whose non-zero elements are all equal, the others zero, as a broadcast of that element
// from a general register, so {2, 2, 0, 0} is stored as {2, 2, 2, 2}: silently wrong
// numbers wherever such a constant is copied in vector registers (a std::vector filled
// from an initializer list, a small array of defaults). The top-level CMakeLists.txt
// turns that code generation off for GCC 12; these tests fail where it is still on.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace frictune {
namespace {

// Each writes its constant through a call the optimiser does not see through, so the
// comparison below reads what the compiled code stored.
__attribute__((noinline)) void StoreDoubles4(double* out) {
  const double values[4] = {2.0, 2.0, 0.0, 0.0};
  for (int i = 0; i < 4; ++i) out[i] = values[i];
}
__attribute__((noinline)) void StoreDoubles8(double* out) {
  const double values[8] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.0, 0.0};
  for (int i = 0; i < 8; ++i) out[i] = values[i];
}
__attribute__((noinline)) void StoreIntegers8(std::int32_t* out) {
  const std::int32_t values[8] = {7, 7, 7, 7, 0, 0, 0, 0};
  for (int i = 0; i < 8; ++i) out[i] = values[i];
}
__attribute__((noinline)) std::vector<double> AppendToTable2(std::vector<double> head) {
  head.insert(head.end(), {2.0, 2.0, 0.0, 0.0});
  return head;
}

TEST(ConstantVector, StoresEqualElementsBesideZerosAsWritten) {
  double four[4];
  StoreDoubles4(four);
  EXPECT_EQ(four[0], 2.0);
  EXPECT_EQ(four[1], 2.0);
  EXPECT_EQ(four[2], 0.0);
  EXPECT_EQ(four[3], 0.0);
  double eight[8];
  StoreDoubles8(eight);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(eight[i], i < 6 ? 0.5 : 0.0) << i;
  std::int32_t integers[8];
  StoreIntegers8(integers);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(integers[i], i < 4 ? 7 : 0) << i;
}

// The case that showed it: a test appending two Stribeck exponents and two zero drag
// coefficients to the eight base parameters got four exponents.
TEST(ConstantVector, InsertsAnInitializerListAsWritten) {
  const std::vector<double> params = AppendToTable2(std::vector<double>(8, 1.0));
  ASSERT_EQ(params.size(), 12u);
  EXPECT_EQ(params[8], 2.0);
  EXPECT_EQ(params[9], 2.0);
  EXPECT_EQ(params[10], 0.0);
  EXPECT_EQ(params[11], 0.0);
}

}  // namespace
}  // namespace frictune
