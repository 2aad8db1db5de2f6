#pragma once
// Internal: the OBJ and MTL parsers' entry points with what read_obj and the tests pass in
// besides the text.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "mmm/core/input_file.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders::detail {

/// What a parse did besides its result, for tests.
struct ParseStats {
    std::size_t arena_bytes = 0;  ///< the scratch arena's size (scratch_arena.hpp), 0 when none
    std::size_t chunks = 0;       ///< chunks the text was read in (obj_chunks.hpp), 0 when it was read line by line
    std::size_t chunks_read_alone = 0;  ///< of those, how many the applying thread parsed again alone
};

/// How the parallel parse cuts the text (tests make the chunks small).
struct ParseTuning {
    /// Texts up to this size are parsed on one thread; larger ones in chunks of about this size.
    std::size_t chunk_bytes = std::size_t{128} << 10;
    /// Take the chunked path even on one thread (the calling thread then reads every chunk
    /// itself): the fuzz target's way to check it without starting a thread per input.
    bool chunks_on_one_thread = false;
};

/// parse_obj. `pages`, when not null, is the file that holds `text`: the parser hands back the
/// pages it has passed (InputFile::release_before), and all of them before the mesh is built.
ObjResult parse_obj_text(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
                         const ObjOptions& options, core::InputFile* pages, ParseStats* stats = nullptr,
                         const ParseTuning& tuning = {});

}  // namespace mmm::loaders::detail
