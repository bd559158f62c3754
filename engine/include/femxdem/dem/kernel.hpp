#pragma once
// Which implementation of the DEM step's two hot loops (the pair forces and
// the integration) runs. Both compute the same IEEE operations in the same
// order wherever the order matters (the sums over pairs and the scatter of
// forces to discs), so their results are bit-identical: the choice is one of
// speed only, never of answer (tests/unit/dem_kernel_test.cpp holds them to
// it). docs/performance.md, "The DEM kernel", measures the two.
//
//   batched  the default: the pair loop in three passes (the pairs' bond
//            data as rows, a branch-free law over all pairs that the
//            compiler vectorises, each disc's forces gathered over its own
//            pairs in pair order and the stress sums), compiled for AVX-512,
//            AVX2 and baseline x86-64 and picked at run time by the
//            processor (GCC function clones).
//   scalar   the reference: one pass, one pair at a time, with branches.
//
// The batched pair pass covers the failure criterion's exponents λ = 1, 2
// and 3; other exponents need pow and run the scalar pass.
namespace femxdem::dem {

enum class ForceKernel { Batched, Scalar };

// Process-wide (the VE calls of a batch run on several threads, all alike).
void set_force_kernel(ForceKernel kernel);
ForceKernel force_kernel();
const char* force_kernel_name(ForceKernel kernel);

// The instruction set the batched kernel runs with on this processor
// ("x86-64-v4", "x86-64-v3", "baseline").
const char* batched_kernel_isa();

}  // namespace femxdem::dem
