#include "core/ply/ply_ascii.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include "core/ply/ply_ascii_chunk.hpp"
#include "core/ply/ply_block_fetcher.hpp"
#include "core/ply/ply_parallel.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace igstudio {
namespace {

// Sixteen bytes per step: the count pass must be cheap next to parsing, and a memchr call
// per ~30-byte line is not.
std::uint64_t countLineBreaks(const char* begin, const char* end) {
    std::uint64_t total = 0;
    const char* p = begin;
#if defined(__SSE2__)
    const __m128i newline = _mm_set1_epi8('\n');
    while (end - p >= 16) {
        // Byte counters go down by one per line break, summed before any can wrap.
        __m128i counters = _mm_setzero_si128();
        for (int block = 0; block < 255 && end - p >= 16; ++block, p += 16) {
            const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
            counters = _mm_sub_epi8(counters, _mm_cmpeq_epi8(bytes, newline));
        }
        const __m128i sums = _mm_sad_epu8(counters, _mm_setzero_si128());
        total += static_cast<std::uint64_t>(_mm_cvtsi128_si64(sums)) +
                 static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(sums, sums)));
    }
#endif
    for (; p < end; ++p) {
        total += *p == '\n' ? 1 : 0;
    }
    return total;
}

// Vertex lines (floats) parse several times slower per byte than face lines (integers), and
// vertices come first: with one chunk per thread the first thread would get most of the work.
// Smaller chunks taken in turn keep both busy.
constexpr std::size_t kChunksPerThread = 8;
// Each thread copies its chunk into a buffer of its own (BlockFetcher); small chunks keep
// those buffers small next to the arrays, however big the file.
constexpr std::size_t kMaxChunkBytes = std::size_t{8} << 20;

struct AsciiSplit {
    unsigned threads = 1;
    std::size_t chunks = 1;
};

AsciiSplit chooseSplit(std::size_t bodyBytes, unsigned requested, std::size_t minBytesPerThread,
                       bool verticesOnly) {
    if (verticesOnly) {
        return {};
    }
    const unsigned available = requested > 0 ? requested : std::thread::hardware_concurrency();
    const std::size_t bySize = bodyBytes / std::max<std::size_t>(minBytesPerThread, 1);
    const auto threads = static_cast<unsigned>(
        std::clamp<std::size_t>(bySize, 1, std::max<std::size_t>(available, 1)));
    const std::size_t chunks =
        std::max<std::size_t>(threads * kChunksPerThread, bodyBytes / kMaxChunkBytes + 1);
    return {threads, threads == 1 ? 1 : std::min(bySize, chunks)};
}

// What one chunk saw after the last element.
struct ChunkTrailing {
    std::optional<std::size_t> begin;  // offset into the chunk
    bool text = false;
};

// Lines after the last element that are not all blank: where they start, for the warning.
void noteTrailingBytes(const PlyBodyContext& context, const std::vector<const char*>& bounds,
                       const std::vector<ChunkTrailing>& chunks, std::uint64_t linesToRead) {
    const bool text = std::any_of(chunks.begin(), chunks.end(),
                                  [](const ChunkTrailing& chunk) { return chunk.text; });
    if (!text || context.trailing == nullptr) {
        return;
    }
    for (std::size_t k = 0; k < chunks.size(); ++k) {
        if (chunks[k].begin) {
            const auto offset =
                static_cast<std::size_t>(bounds[k] - context.bytes.data()) + *chunks[k].begin;
            *context.trailing =
                PlyTrailingBytes{offset, context.header.headerLines + linesToRead + 1};
            return;
        }
    }
}

}  // namespace

FaceDropStats readAsciiBody(const PlyBodyContext& context, const PlyThreading& threading) {
    const PlyHeader& header = context.header;
    std::vector<std::uint64_t> firstLines(header.elements.size() + 1, 0);
    for (std::size_t i = 0; i < header.elements.size(); ++i) {
        firstLines[i + 1] = firstLines[i] + header.elements[i].count;
    }
    const std::size_t lastElement =
        context.verticesOnly ? context.layout.vertexElement : header.elements.size() - 1;
    const std::uint64_t linesToRead = firstLines[lastElement + 1];

    const char* body = context.bytes.data() + header.dataOffset;
    const char* bodyEnd = context.bytes.data() + context.bytes.size();
    const AsciiSplit split =
        chooseSplit(static_cast<std::size_t>(bodyEnd - body), threading.threads,
                    threading.minBytesPerThread, context.verticesOnly);
    // The first touch of the arrays (tens of MB for a big model) on two threads at once.
    runInParallel(split.threads > 1 ? 2 : 1, [&](std::size_t job) {
        if (job == 0) {
            sizeVertexArrays(context);
        }
        if (job == 1 || split.threads == 1) {
            sizeTriangles(context);
        }
    });

    // Chunk k is [bounds[k], bounds[k + 1]), each starting right after a line break. No chunk
    // is empty: an empty chunk after a last line without a line break would start counting
    // at that line again.
    std::vector<const char*> bounds{body};
    for (std::size_t k = 1; k < split.chunks; ++k) {
        const char* guess = body + (bodyEnd - body) * static_cast<std::ptrdiff_t>(k) /
                                       static_cast<std::ptrdiff_t>(split.chunks);
        guess = std::max(guess, bounds.back());
        const void* lineBreak = std::memchr(guess, '\n', static_cast<std::size_t>(bodyEnd - guess));
        const char* start =
            lineBreak == nullptr ? bodyEnd : static_cast<const char*>(lineBreak) + 1;
        if (start != bounds.back() && start != bodyEnd) {
            bounds.push_back(start);
        }
    }
    bounds.push_back(bodyEnd);
    const std::size_t chunks = bounds.size() - 1;

    // Job k reads chunk k (with several threads, out of the file into its thread's buffer:
    // one copy out of the page cache is cheaper here than touching the mapping, see
    // BlockFetcher), counts its line breaks for the jobs after it, then parses it from the
    // line all earlier chunks' breaks add up to. Job k only waits for jobs before it, which
    // count before they parse, so threads taking the jobs in order cannot deadlock.
    constexpr std::uint64_t kNotCounted = ~std::uint64_t{0};
    std::vector<std::atomic<std::uint64_t>> breaks(chunks);
    for (std::atomic<std::uint64_t>& count : breaks) {
        count.store(kNotCounted);
    }
    const bool copyChunks = chunks > 1 && context.fileDescriptor >= 0;
    std::vector<BlockFetcher> fetchers;
    fetchers.reserve(split.threads);
    for (unsigned t = 0; t < split.threads; ++t) {
        fetchers.emplace_back(context.bytes, copyChunks ? context.fileDescriptor : -1,
                              context.source);
    }
    const std::size_t face = context.layout.faceElement;
    const std::uint64_t faceBegin = face == kNoIndex ? 0 : firstLines[face];
    const std::uint64_t faceEnd = face == kNoIndex ? 0 : firstLines[face + 1];
    std::vector<std::optional<TriangleSink>> sinks(chunks);
    std::vector<std::exception_ptr> errors(chunks);
    std::vector<ChunkTrailing> trailing(chunks);
    auto job = [&](std::size_t k, std::size_t worker) {
        const auto size = static_cast<std::size_t>(bounds[k + 1] - bounds[k]);
        const char* begin = nullptr;
        try {
            begin = fetchers[worker].fetch(
                static_cast<std::size_t>(bounds[k] - context.bytes.data()), size);
            breaks[k].store(countLineBreaks(begin, begin + size));
        } catch (...) {
            errors[k] = std::current_exception();
            breaks[k].store(0);  // later jobs must not wait forever; this error comes first
        }
        breaks[k].notify_all();
        std::uint64_t firstLine = 0;
        for (std::size_t j = 0; j < k; ++j) {
            breaks[j].wait(kNotCounted);
            firstLine += breaks[j].load();
        }
        const std::uint64_t firstFace = std::clamp(firstLine, faceBegin, faceEnd) - faceBegin;
        sinks[k].emplace(context.mesh.triangles, static_cast<std::size_t>(firstFace),
                         context.layout.vertexCount, chunks == 1, context.indexBase);
        if (errors[k]) {
            return;
        }
        try {
            AsciiChunk chunk(context, firstLines, linesToRead, begin, begin + size, firstLine,
                             k + 1 == chunks, !copyChunks, *sinks[k]);
            chunk.parse();
            trailing[k] = {chunk.trailingBegin(), chunk.hasTrailingText()};
        } catch (...) {
            errors[k] = std::current_exception();
        }
    };
    runInOrderOnWorkers(chunks, split.threads, job);
    // The first error in file order is the one a sequential reader would have met.
    for (const std::exception_ptr& error : errors) {
        if (error) {
            std::rethrow_exception(error);
        }
    }

    noteTrailingBytes(context, bounds, trailing, linesToRead);

    std::vector<TriangleSink> finished;
    finished.reserve(chunks);
    for (std::optional<TriangleSink>& sink : sinks) {
        finished.push_back(std::move(*sink));
    }
    FaceDropStats stats;
    for (TriangleSink& sink : finished) {
        stats.merge(sink.takeStats());
    }
    if (face != kNoIndex) {
        assembleTriangles(context.mesh.triangles, finished);
    }
    return stats;
}

}  // namespace igstudio
