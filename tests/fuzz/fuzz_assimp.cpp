// libFuzzer target for the assimp front door (MMM_FUZZ=ON, clang): fuzz_assimp_check.hpp's checks
// with the reader process's work done in this process: mmm_assimp_read (compiled in, so mmm's
// side of it is instrumented) reads the file, its scene is written to bytes and read back by the
// wire's reader, as mmm-assimp-read and read_assimp do on a pipe. assimp itself is not
// instrumented: its crashes and hangs show, its silent memory errors do not; its out-of-memory
// aborts are triaged by tests/fuzz/campaign.sh.
#include "assimp/assimp_process.hpp"
#include "assimp_wire.hpp"
#include "fuzz_assimp_check.hpp"

namespace {

using namespace mmm;

bool read_here(const std::string& file, const mmm_assimp_limits& limits, const loaders::AssimpCaps&, assimp_wire::Reply& reply,
               loaders::detail::ReaderFailure&) {
    assimp_wire::StringSink sink;
    const mmm_assimp_scene* scene = mmm_assimp_read(file.c_str(), &limits);
    // (The reader process names the importer before it reads; here the scene's own name will do.)
    const bool written = assimp_wire::write_opening(sink, scene->importer) && assimp_wire::write_scene(sink, *scene);
    mmm_assimp_release(scene);
    loaders::fuzz::require(written, "the module's scene could not be written");
    assimp_wire::StringSource source(sink.bytes);
    assimp_wire::ReadResult read = assimp_wire::read_opening(source, reply);
    if (read.ok()) read = assimp_wire::read_scene(source, {limits.max_vertices, limits.max_triangles, limits.max_materials}, reply);
    if (!read.ok()) std::fprintf(stderr, "%s\n", read.why.c_str());
    loaders::fuzz::require(read.ok(), "the wire's reader refused the module's own scene");
    return true;
}

loaders::AssimpResult read_in_process(const std::filesystem::path& path, const loaders::ObjOptions& options) {
    return loaders::detail::read_assimp_with(path, options, read_here);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_assimp(std::string_view(reinterpret_cast<const char*>(data), size), read_in_process);
    return 0;
}
