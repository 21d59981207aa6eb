#pragma once
// The instruction sets the engine's vector kernels are built for (sim/isa/*.cpp: the batched
// sphere–sphere contacts of pair_batch.h and the plate walls of plate_walls.h). Each kernel file
// is compiled once per instruction set, each copy in its own namespace, and the engine picks
// one at run time from what the CPU has, or the one the CMake option HOTBED_ISA forces. The rest
// of the engine is built for baseline x86-64, so one binary runs on any x86-64 CPU.

#include <string_view>

namespace hotbed::sim {

enum class Isa { kBaseline, kAvx2, kAvx512 };

std::string_view isa_name(Isa isa);

/// The ISA the kernels run with: HOTBED_ISA when the build forces one, else the widest this
/// CPU supports among those built.
Isa selected_isa();

}  // namespace hotbed::sim
