// The built-in policy's bytes (see builtin_policy.h). The assembler includes
// the JSON file named by NINETY_BUILTIN_POLICY (set by CMake) as read-only
// data: a 380 KB string literal would break the ISO limit -Wpedantic checks.
#include "rl/builtin_policy.h"

#ifndef NINETY_BUILTIN_POLICY
#error "NINETY_BUILTIN_POLICY must be the quoted path of the policy file to embed (CMakeLists.txt sets it)"
#endif

__asm__(".section .rodata\n"
        ".balign 16\n"
        "ninety_builtin_policy_begin:\n"
        ".incbin \"" NINETY_BUILTIN_POLICY "\"\n"
        "ninety_builtin_policy_end:\n"
        ".previous\n");

extern "C" const char ninety_builtin_policy_begin[];
extern "C" const char ninety_builtin_policy_end[];

namespace ninety::rl {

std::string builtin_policy_json() { return std::string(ninety_builtin_policy_begin, ninety_builtin_policy_end); }

const char* builtin_policy_source() { return NINETY_BUILTIN_POLICY; }

}  // namespace ninety::rl
