#include "core/ply_ascii.hpp"

#include <algorithm>
#include <cstring>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

#include "core/ply_ascii_chunk.hpp"

namespace igstudio {
namespace {

// Eight bytes at a time: about 10x faster than memchr per line on ~30-byte lines.
std::uint64_t countLineBreaks(const char* begin, const char* end) {
    constexpr std::uint64_t kLow7 = 0x7f7f7f7f7f7f7f7fULL;
    constexpr std::uint64_t kNewlines = 0x0a0a0a0a0a0a0a0aULL;
    constexpr std::uint64_t kEvenBytes = 0x00ff00ff00ff00ffULL;
    std::uint64_t total = 0;
    const char* p = begin;
    while (end - p >= 8) {
        // Per-byte counters in one word, flushed before any of them can reach 256.
        std::uint64_t counters = 0;
        for (int block = 0; block < 255 && end - p >= 8; ++block, p += 8) {
            std::uint64_t word = 0;
            std::memcpy(&word, p, 8);
            const std::uint64_t x = word ^ kNewlines;
            const std::uint64_t zero = ~(((x & kLow7) + kLow7) | x | kLow7);
            counters += zero >> 7;
        }
        const std::uint64_t pairs = (counters & kEvenBytes) + ((counters >> 8) & kEvenBytes);
        total += (pairs * 0x0001000100010001ULL) >> 48;
    }
    for (; p < end; ++p) {
        total += *p == '\n' ? 1 : 0;
    }
    return total;
}

unsigned chooseThreads(std::size_t bodyBytes, unsigned requested, std::size_t minBytesPerThread,
                       bool verticesOnly) {
    if (verticesOnly) {
        return 1;
    }
    const unsigned available = requested > 0 ? requested : std::thread::hardware_concurrency();
    const std::size_t bySize = bodyBytes / std::max<std::size_t>(minBytesPerThread, 1);
    return static_cast<unsigned>(
        std::clamp<std::size_t>(bySize, 1, std::max<std::size_t>(available, 1)));
}

// Runs job(0) .. job(count - 1), job(0) on this thread. A thread that cannot be started
// leaves its job to this thread rather than failing the load.
template <class Job>
void runInParallel(std::size_t count, const Job& job) {
    std::vector<std::thread> workers;
    std::vector<std::size_t> leftOver;
    for (std::size_t k = 1; k < count; ++k) {
        try {
            workers.emplace_back(job, k);
        } catch (const std::system_error&) {
            leftOver.push_back(k);
        }
    }
    job(0);
    for (const std::size_t k : leftOver) {
        job(k);
    }
    for (std::thread& worker : workers) {
        worker.join();
    }
}

}  // namespace

FaceDropStats readAsciiBody(const PlyBodyContext& context, const PlyAsciiThreading& threading) {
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
    const unsigned threads =
        chooseThreads(static_cast<std::size_t>(bodyEnd - body), threading.threads,
                      threading.minBytesPerThread, context.verticesOnly);

    // Chunk k is [bounds[k], bounds[k + 1]), each starting right after a line break.
    std::vector<const char*> bounds{body};
    for (unsigned k = 1; k < threads; ++k) {
        const char* guess = body + (bodyEnd - body) * static_cast<std::ptrdiff_t>(k) / threads;
        guess = std::max(guess, bounds.back());
        const void* lineBreak = std::memchr(guess, '\n', static_cast<std::size_t>(bodyEnd - guess));
        bounds.push_back(lineBreak == nullptr ? bodyEnd : static_cast<const char*>(lineBreak) + 1);
    }
    bounds.push_back(bodyEnd);
    const std::size_t chunks = bounds.size() - 1;

    std::vector<std::uint64_t> chunkLines(chunks + 1, 0);
    if (chunks > 1) {
        std::vector<std::uint64_t> breaks(chunks, 0);
        runInParallel(chunks - 1, [&](std::size_t k) {
            breaks[k] = countLineBreaks(bounds[k], bounds[k + 1]);
        });
        for (std::size_t k = 0; k < chunks; ++k) {
            chunkLines[k + 1] = chunkLines[k] + breaks[k];
        }
    }

    const std::size_t face = context.layout.faceElement;
    const std::uint64_t faceBegin = face == kNoIndex ? 0 : firstLines[face];
    const std::uint64_t faceEnd = face == kNoIndex ? 0 : firstLines[face + 1];
    std::vector<TriangleSink> sinks;
    sinks.reserve(chunks);
    for (std::size_t k = 0; k < chunks; ++k) {
        const std::uint64_t from = std::clamp(chunkLines[k], faceBegin, faceEnd);
        const std::uint64_t to =
            k + 1 < chunks ? std::clamp(chunkLines[k + 1], faceBegin, faceEnd) : faceEnd;
        const auto offset = static_cast<std::size_t>(from - faceBegin);
        sinks.emplace_back(context.triangles.data() + offset, offset,
                           static_cast<std::size_t>(to - from), context.layout.vertexCount);
    }

    std::vector<std::exception_ptr> errors(chunks);
    auto parseChunk = [&](std::size_t k) {
        try {
            AsciiChunk chunk(context, firstLines, linesToRead, bounds[k], bounds[k + 1],
                             chunkLines[k], k + 1 == chunks, sinks[k]);
            chunk.parse();
        } catch (...) {
            errors[k] = std::current_exception();
        }
    };
    runInParallel(chunks, parseChunk);
    // The first error in file order is the one a sequential reader would have met.
    for (const std::exception_ptr& error : errors) {
        if (error) {
            std::rethrow_exception(error);
        }
    }

    FaceDropStats stats;
    for (const TriangleSink& sink : sinks) {
        stats.merge(sink.stats());
    }
    if (face != kNoIndex) {
        assembleTriangles(context.triangles, sinks);
    }
    return stats;
}

}  // namespace igstudio
