// The hot loops once per instruction set, and the choice between them.
//
// Why our own dispatch and not the compilers' function multiversioning (target_clones): Clang
// 14 silently ignores target_clones on a definition whose earlier declaration lacks the
// attribute and compiles the body once, for the first target listed, under the plain name, so
// every caller ran AVX-512 code on any CPU. Here each build is an ordinary function with a
// `target` attribute, the table of the one in use is chosen once, at first use, with the CPU
// test every supported compiler has (__builtin_cpu_supports, which also checks that the OS
// saves the wider registers), and MMM_MAX_ISA caps it so that every build can be run and
// compared on one machine.
#include <atomic>
#include <cstdlib>
#include <string_view>

#include "kernel_loops.hpp"
#include "kernels.hpp"

namespace mmm::morph {
namespace detail {
namespace {

#if defined(__x86_64__) && defined(__GNUC__) && !defined(MMM_MORPH_BASELINE_ONLY)
#define MMM_MORPH_X86_BUILDS 1
#endif

/// One table per instruction set: the loop bodies inlined into functions compiled for it.
#define MMM_MORPH_KERNEL_TABLE(table, attribute)                                                          \
    attribute void table##_lerp(const float* a, const float* b, double t, float* out, std::size_t n) {   \
        loops::lerp_interior(a, b, t, out, n);                                                            \
    }                                                                                                     \
    attribute void table##_renormalize(glm::vec3* normals, std::size_t count) {                           \
        loops::renormalize_range(reinterpret_cast<float*>(normals), count);                               \
    }                                                                                                     \
    attribute void table##_add_term(double* sum, const float* to, const double* from, double w,          \
                                    std::size_t n) {                                                      \
        loops::add_term(sum, to, from, w, n);                                                             \
    }                                                                                                     \
    constexpr KernelTable table{table##_lerp, table##_renormalize, table##_add_term};

MMM_MORPH_KERNEL_TABLE(k_baseline, )
#ifdef MMM_MORPH_X86_BUILDS
MMM_MORPH_KERNEL_TABLE(k_avx2, __attribute__((target("avx2"))))
MMM_MORPH_KERNEL_TABLE(k_avx512f, __attribute__((target("avx512f"))))
#endif
#undef MMM_MORPH_KERNEL_TABLE

const KernelTable& table_of(KernelIsa isa) {
#ifdef MMM_MORPH_X86_BUILDS
    if (isa == KernelIsa::avx512f) return k_avx512f;
    if (isa == KernelIsa::avx2) return k_avx2;
#endif
    (void)isa;
    return k_baseline;
}

std::atomic<const KernelTable*> g_active{nullptr};
std::atomic<KernelIsa> g_active_isa{KernelIsa::baseline};

KernelIsa widest_supported() {
    KernelIsa widest = KernelIsa::baseline;
    for (KernelIsa isa : {KernelIsa::avx2, KernelIsa::avx512f})
        if (cpu_runs(isa)) widest = isa;
    return widest;
}

void activate(KernelIsa isa) {
    g_active_isa.store(isa, std::memory_order_relaxed);
    g_active.store(&table_of(isa), std::memory_order_release);
}

}  // namespace

KernelIsa choose_kernel_isa(KernelIsa widest, const char* cap) {
    if (cap == nullptr || *cap == '\0') return widest;
    const std::optional<KernelIsa> limit = parse_kernel_isa(cap);
    if (!limit) return KernelIsa::baseline;  // an unreadable cap must not widen anything
    return static_cast<int>(*limit) < static_cast<int>(widest) ? *limit : widest;
}

const KernelTable& active_kernels() {
    const KernelTable* table = g_active.load(std::memory_order_acquire);
    if (table != nullptr) return *table;
    // Two threads may both get here; they choose the same table.
    activate(choose_kernel_isa(widest_supported(), std::getenv("MMM_MAX_ISA")));
    return *g_active.load(std::memory_order_acquire);
}

}  // namespace detail

std::string_view kernel_isa_name(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::avx2: return "avx2";
        case KernelIsa::avx512f: return "avx512f";
        case KernelIsa::baseline: break;
    }
    return "baseline";
}

std::optional<KernelIsa> parse_kernel_isa(std::string_view name) {
    for (KernelIsa isa : {KernelIsa::baseline, KernelIsa::avx2, KernelIsa::avx512f})
        if (name == kernel_isa_name(isa)) return isa;
    return std::nullopt;
}

bool cpu_runs(KernelIsa isa) {
    if (isa == KernelIsa::baseline) return true;
#ifdef MMM_MORPH_X86_BUILDS
    __builtin_cpu_init();
    if (isa == KernelIsa::avx2) return __builtin_cpu_supports("avx2");
    if (isa == KernelIsa::avx512f) return __builtin_cpu_supports("avx512f");
#endif
    return false;
}

KernelIsa kernel_isa() {
    detail::active_kernels();
    return detail::g_active_isa.load(std::memory_order_relaxed);
}

bool use_kernel_isa(KernelIsa isa) {
    if (!cpu_runs(isa)) return false;
    detail::activate(isa);
    return true;
}

}  // namespace mmm::morph
