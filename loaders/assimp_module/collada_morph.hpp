#pragma once
// A Collada file's morph controllers, read by mmm inside the reader process, because assimp 5.2
// cannot: its parser never reads a <morph>'s <targets> inputs and keeps the '#' of the base's
// URI, so a node that instances a morph controller draws nothing (and a file that also draws a
// plain mesh fails to import). loaders/README.md, "Collada morph controllers", has the whole story.
//
// Two passes around assimp's read of the file:
//   prepare  parses the XML (pugixml, as assimp does), checks every morph controller and writes
//            the text assimp reads instead of the file: each morph controller replaced by a copy of
//            its base geometry under a fresh id (a "stand-in"), which the nodes that instanced the
//            controller now instance, so assimp builds the base meshes and mmm knows which they are;
//   attach   rebuilds, from the XML, the vertices assimp's Collada loader makes of each stand-in
//            (one per corner of the primitives, in document order) and, where they are exactly
//            assimp's, adds each target as an aiAnimMesh in that same order. Where they are not,
//            the base is drawn without its shapes, with a warning: a wrong shape is never drawn.
// The file is untrusted: counts are checked against the text before anything is allocated for
// them, every index against its array, and every problem is a located note, never an exception.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

struct aiScene;

namespace mmm::collada_morph {

/// A located message (mmm_assimp_note's fields).
struct Note {
    bool error = true;
    int code = 0;  ///< MMM_ASSIMP_NOTE_*
    std::uint64_t line = 0, column = 0;
    std::string message;
};

class Morphs {
public:
    Morphs();
    ~Morphs();
    Morphs(const Morphs&) = delete;
    Morphs& operator=(const Morphs&) = delete;

    /// Reads the morph controllers of the Collada text `text`. Returns false when one is
    /// malformed (error notes say where); true otherwise, with rewritten() the text assimp is to
    /// read ("" when the file has no morph controller, or is not XML pugixml reads: assimp then
    /// reads the file as it is and reports its own errors). `max_shapes`: the most targets.
    bool prepare(std::string_view text, std::uint64_t max_shapes);

    /// The text assimp reads instead of the file; "" to read the file itself.
    const std::string& rewritten() const { return rewritten_; }

    /// After assimp has read rewritten(): adds each controller's targets to the meshes assimp
    /// built of its stand-in, as aiAnimMesh in their vertex order (name: the target geometry's
    /// name, else its id; weight: the MORPH_WEIGHT; positions absolute: a RELATIVE target is
    /// added to the base). Returns false when they would hold more than `max_vertices` vertices
    /// (an error note says so); a stand-in whose meshes are not the vertices mmm expects gets no
    /// shapes and a warning.
    bool attach(aiScene& scene, std::uint64_t max_vertices);

    /// Notes in the order they were found.
    const std::vector<Note>& notes() const { return notes_; }

    struct State;

private:
    std::unique_ptr<State> state_;
    std::string rewritten_;
    std::vector<Note> notes_;
};

}  // namespace mmm::collada_morph
