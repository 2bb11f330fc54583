// @file fuzz_entry.hpp: the one entry point of the fuzzer and of its replay driver. An input is a
// model file, optionally followed by a line `#%state` and a state file (eval's --state JSON); the
// entry point runs what `impactgen generate` and `impactgen eval` do with them (read_model,
// check_model, the symbolic stage and emit_header, read_state, state_residuals) and aborts on a
// broken contract.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace impactgen_fuzz {

// the line that separates the model text from the state text in a fuzz input
inline constexpr std::string_view kStateSeparator = "\n#%state\n";

}  // namespace impactgen_fuzz

// libFuzzer's entry point (also called by the replay driver, fuzz/replay_main.cpp): runs one
// input through the stages; returns 0, or aborts with a message when a stage lies
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
