#include "femxdem/dem/kernel.hpp"

#include <atomic>

namespace femxdem::dem {
namespace {
std::atomic<ForceKernel> g_kernel{ForceKernel::Batched};
}  // namespace

void set_force_kernel(ForceKernel kernel) {
  g_kernel.store(kernel, std::memory_order_relaxed);
}

ForceKernel force_kernel() {
  return g_kernel.load(std::memory_order_relaxed);
}

const char* force_kernel_name(ForceKernel kernel) {
  return kernel == ForceKernel::Batched ? "batched" : "scalar";
}

const char* batched_kernel_isa() {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__EMSCRIPTEN__)
  // The order GCC's clone resolver tries them in.
  __builtin_cpu_init();
  if (__builtin_cpu_supports("x86-64-v4")) return "x86-64-v4";
  if (__builtin_cpu_supports("x86-64-v3")) return "x86-64-v3";
  return "baseline";
#else
  return "baseline";
#endif
}

}  // namespace femxdem::dem
