// `shadegraph render`: one GL context and one program cache for the whole batch; a graph that
// fails is reported and the batch goes on.
#include "cli/render_command.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include "cli/commands.h"
#include "cli/image_writer.h"
#include "cli/libraries.h"
#include "cli/manifest.h"
#include "codegen/codegen.h"
#include "graph/json_io.h"
#include "graph/overrides.h"
#include "graph/validate.h"
#include "graph/sweep.h"
#include "graph/variations.h"
#include "render/egl_context.h"
#include "render/renderer.h"

namespace cli {

namespace fs = std::filesystem;

namespace {

bool isImagePath(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".exr";
}

// Renders one graph; returns an exit code and prints what went wrong.
// Where `file`'s image goes: -o itself when it names one image, else a file of its stem in -o.
// One image to make: a graph, and which variation of it (-1: the graph as it is).
struct Job {
    std::string file;
    long sweep = -1;      // the sweep's point; -1: no sweep
    long variation = -1;  // -1: the graph's own values
    long frame = -1;      // -1: no animation (time 0)
    fs::path target;
};

fs::path imageFor(const RenderArgs& args, const std::string& file, bool toFile, long sweep, long variation, long frame) {
    if (toFile) return fs::path(args.output);
    std::string name = fs::path(file).stem().string();
    char suffix[32];
    if (sweep >= 0) {
        std::snprintf(suffix, sizeof suffix, "_s%04ld", sweep);
        name += suffix;
    }
    if (variation >= 0) {
        std::snprintf(suffix, sizeof suffix, "_v%04ld", variation);
        name += suffix;
    }
    if (frame >= 0) {
        std::snprintf(suffix, sizeof suffix, "_%04ld", frame);
        name += suffix;
    }
    return fs::path(args.output) / (name + "." + args.format);
}

// Plain decimal digits, at most `maxDigits` of them (no sign, no overflow): the numbers of --frames and --shard.
template <typename Integer>
bool parseDigits(const std::string& digits, size_t maxDigits, Integer& out) {
    if (digits.empty() || digits.size() > maxDigits || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    out = static_cast<Integer>(std::stoul(digits));
    return true;
}

// "A:B" with 0 <= A <= B: the frames of an image sequence, both ends included.
std::optional<std::pair<long, long>> parseFrames(const std::string& text) {
    const size_t colon = text.find(':');
    long first = 0, last = 0;
    if (colon == std::string::npos || !parseDigits(text.substr(0, colon), 7, first) || !parseDigits(text.substr(colon + 1), 7, last) ||
        last < first)
        return std::nullopt;
    return std::pair{first, last};
}

// Every image of the batch in order: graphs x sweep points x variations x frames.
std::vector<Job> expandJobs(const RenderArgs& args, bool toFile, const graph::Sweep* sweep,
                            std::optional<std::pair<long, long>> frames) {
    std::vector<Job> jobs;
    const long points = sweep ? static_cast<long>(sweep->points.size()) : 1;
    const long variations = args.variations > 0 ? args.variations : 1;
    const long firstFrame = frames ? frames->first : -1, lastFrame = frames ? frames->second : -1;
    for (const std::string& file : args.graphs)
        for (long p = 0; p < points; ++p)
            for (long v = 0; v < variations; ++v)
                for (long f = firstFrame; f <= lastFrame; ++f) {
                    const long point = sweep ? p : -1, variation = args.variations > 0 ? v : -1;
                    jobs.push_back({file, point, variation, f, imageFor(args, file, toFile, point, variation, f)});
                }
    return jobs;
}

// "i/N" with 0 <= i < N: this process renders jobs i, i + N, i + 2N, ... of the batch, so N
// processes given the same command line render every job exactly once.
struct Shard {
    size_t index = 0;
    size_t count = 1;
    bool takes(size_t job) const { return job % count == index; }
};

std::optional<Shard> parseShard(const std::string& text, std::string* error) {
    if (text.empty()) return Shard{};
    const size_t slash = text.find('/');
    Shard shard;
    if (slash == std::string::npos || !parseDigits(text.substr(0, slash), 9, shard.index) ||
        !parseDigits(text.substr(slash + 1), 9, shard.count) ||
        shard.count == 0 || shard.index >= shard.count) {
        *error = "--shard must be i/N with 0 <= i < N (e.g. 3/16: the fourth of 16 slices), got \"" + text + "\"";
        return std::nullopt;
    }
    return shard;
}

// "[12/400] 3.1 images/s, 2 min 6 s left  graphs/g.json": the terminal's progress line, the rate
// from the images this process has rendered (not those it skipped).
std::string progressLine(size_t done, size_t total, size_t rendered, std::chrono::steady_clock::time_point start,
                         const std::string& file) {
    std::string line = "[" + std::to_string(done + 1) + "/" + std::to_string(total) + "]";
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rendered > 0 && elapsed > 0.0) {
        const double rate = static_cast<double>(rendered) / elapsed;
        const long left = std::lround(static_cast<double>(total - done) / rate);
        char text[96];
        if (left >= 60) std::snprintf(text, sizeof text, " %.1f images/s, %ld min %ld s left", rate, left / 60, left % 60);
        else std::snprintf(text, sizeof text, " %.1f images/s, %ld s left", rate, left);
        line += text;
    }
    return line + "  " + file;
}

// What the manifest says of one finished image.
nlohmann::ordered_json manifestLine(const Job& job, const RenderArgs& args, const graph::Sweep& sweep,
                                    const std::vector<graph::SampledValue>& sampled, const Timings& timings) {
    nlohmann::ordered_json line;
    line["image"] = job.target.string();
    line["graph"] = job.file;
    line["graph_hash"] = fileHash(job.file);
    line["size"] = args.size;
    line["samples"] = args.samples;
    if (args.mesh) line["mesh"] = *args.mesh;
    if (!args.overrides.empty()) line["set"] = overrideValues(args.overrides);
    if (job.sweep >= 0) {
        line["sweep"] = job.sweep;
        nlohmann::ordered_json values = nlohmann::ordered_json::object();
        for (const graph::Override& o : sweep.points[static_cast<size_t>(job.sweep)]) values[o.node + "." + o.name] = o.value;
        line["sweep_values"] = values;
    }
    if (job.variation >= 0) {
        line["variation"] = job.variation;
        line["seed"] = args.seed;
        line["values"] = sampledValues(sampled);
    }
    if (job.frame >= 0) {
        line["frame"] = job.frame;
        line["time"] = static_cast<double>(job.frame) / args.fps;
    }
    if (!args.shard.empty()) line["shard"] = args.shard;
    addTimings(line, timings);
    return line;
}

// Draws one job into *out (the batch's ImageWriter writes it).
int renderOne(const Job& job, const RenderArgs& args, const std::vector<graph::Override>& commandLine,
              const std::vector<graph::VaryInput>& vary, const graph::Sweep& sweep, render::Renderer& renderer,
              std::vector<graph::SampledValue>* sampled, render::Image* out, Timings* timings) {
    const auto started = std::chrono::steady_clock::now();
    std::vector<graph::Override> overrides = commandLine;
    if (job.sweep >= 0) {
        const auto& point = sweep.points[static_cast<size_t>(job.sweep)];
        overrides.insert(overrides.end(), point.begin(), point.end());
    }
    const std::string& file = job.file;
    graph::LoadResult loaded = loadGraph(file);
    std::vector<graph::Diagnostic> problems = loaded.diagnostics;
    const graph::NodeRegistry& types = libraries().types();
    if (loaded.ok() && job.variation >= 0) {
        // Sampled first, so that --set (applied next) fixes what it names; those are not sampled.
        *sampled = graph::sampleVariation(loaded.graph, types, args.seed,
                                          static_cast<unsigned long long>(job.variation), vary, &problems);
        sampled->erase(std::remove_if(sampled->begin(), sampled->end(),
                                      [&](const graph::SampledValue& v) {
                                          return std::any_of(overrides.begin(), overrides.end(), [&](const graph::Override& o) {
                                              return o.node == v.node && o.name == v.input;
                                          });
                                      }),
                       sampled->end());
        graph::applySamples(loaded.graph, *sampled);
    }
    if (loaded.ok() && !overrides.empty() && !graph::hasErrors(problems)) {
        const std::vector<graph::Diagnostic> set = graph::applyOverrides(loaded.graph, types, overrides);
        problems.insert(problems.end(), set.begin(), set.end());
    }
    // Before validation, so that a mesh file named by --mesh must exist like the file's own.
    if (args.mesh) loaded.graph.preview.mesh = *args.mesh;
    if (loaded.ok() && !graph::hasErrors(problems)) {
        std::vector<graph::Diagnostic> valid = validateWithLibraries(loaded.graph);
        problems.insert(problems.end(), valid.begin(), valid.end());
    }
    if (loaded.ok() && args.confine) {
        const std::vector<graph::Diagnostic> outside = graph::checkConfinement(loaded.graph, types);
        problems.insert(problems.end(), outside.begin(), outside.end());
    }
    codegen::Result generated;
    if (!graph::hasErrors(problems)) {
        generated = codegen::generate(loaded.graph, types);
        problems.insert(problems.end(), generated.diagnostics.begin(), generated.diagnostics.end());
    }
    for (auto d : problems) {
        if (d.file.empty()) d.file = file;
        std::fprintf(stderr, "%s\n", d.format().c_str());
    }
    if (graph::hasErrors(problems)) return kInvalid;

    render::RenderSettings settings;
    settings.width = settings.height = args.size;
    settings.samples = args.samples;
    settings.detail = loaded.graph.preview.detail == "coarse" ? render::MeshDetail::Coarse : render::MeshDetail::Fine;
    std::string error;
    renderer.setTime(job.frame >= 0 ? static_cast<double>(job.frame) / args.fps : 0.0);
    const graph::Preview preview = graph::scenePreview(loaded.graph);
    timings->prepare = secondsSince(started);
    const auto drawStarted = std::chrono::steady_clock::now();
    auto image = renderer.render(generated.program, preview, settings, &error);
    timings->draw = secondsSince(drawStarted);
    if (!image) {
        std::fprintf(stderr, "%s: error: %s\n", file.c_str(), error.c_str());
        // Shaders that do not build (custom code the driver refuses) and textures are the graph's.
        return renderer.lastFailureIsTheGraphs() ? kInvalid : kSystem;
    }
    for (const graph::Diagnostic& note : renderer.textures().anisotropyNotes(generated.program.samplers))
        std::fprintf(stderr, "%s: warning: %s\n", file.c_str(), note.message.c_str());
    const std::vector<std::string> meshWarnings = renderer.meshWarnings(preview.mesh);
    if (!meshWarnings.empty()) {
        std::string readers;
        for (const std::string& id : graph::nodesReadingTexcoord(loaded.graph, types)) readers += (readers.empty() ? "" : ", ") + id;
        for (const std::string& warning : meshWarnings)
            std::fprintf(stderr, "%s: warning: %s%s\n", file.c_str(), warning.c_str(),
                         readers.empty() ? "" : ("; nodes that read (s, t): " + readers).c_str());
    }
    *out = std::move(*image);
    return kOk;
}

// Ends a graph that takes longer than --timeout. A GL draw cannot be interrupted, so the watchdog
// reports the graph as failed and starts this program again (execv keeps the pid and the
// terminal) on the rest of the batch, carrying the counts for the summary; every image already
// written stays (they are renamed into place only when complete).
class Watchdog {
public:
    Watchdog(const RenderArgs& args, const std::vector<Job>& batch, bool progress, size_t jobs, ImageWriter& writer)
        : m_args(args), m_batch(batch), m_progress(progress), m_jobs(jobs), m_writer(writer) {
        if (args.timeout > 0.0) m_thread = std::thread([this] { run(); });
    }
    ~Watchdog() {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_quit = true;
        }
        m_wake.notify_all();
        if (m_thread.joinable()) m_thread.join();
    }
    void start(size_t graph, int failed, int worst) {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_graph = graph;
        m_failed = failed;
        m_worst = worst;
        m_deadline = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(m_args.timeout));
        m_running = true;
        m_wake.notify_all();
    }
    void stop() {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_running = false;
    }

private:
    void run() {
        std::unique_lock<std::mutex> lock(m_mutex);
        while (!m_quit) {
            if (!m_running) {
                m_wake.wait(lock);
                continue;
            }
            if (m_wake.wait_until(lock, m_deadline) != std::cv_status::timeout || !m_running) continue;
            if (std::chrono::steady_clock::now() < m_deadline) continue;
            timedOut();  // does not return
        }
    }
    [[noreturn]] void timedOut() {
        const size_t total = m_batch.size();  // the batch's jobs; m_jobs of them are this shard's
        std::fprintf(stderr, "%s%s: error: took longer than --timeout %g s; skipped\n", m_progress ? "\r\033[K" : "",
                     m_batch[m_graph].file.c_str(), m_args.timeout);
        // The images drawn before this graph are written (with their manifest lines) first.
        m_writer.drain();
        const int failed = m_failed + 1 + m_writer.failed();
        const int worst = std::max({m_worst, m_writer.worst(), static_cast<int>(kInvalid)});
        std::fflush(stdout);
        std::fflush(stderr);
        if (m_graph + 1 >= total || m_args.commandLine.empty()) {
            std::fprintf(stderr, "%d of %zu graphs failed\n", failed, m_jobs);
            std::fflush(stderr);
            std::_Exit(worst);
        }
        // The command line as given, without the counts of an earlier restart, and the new counts.
        std::vector<std::string> argv;
        for (size_t k = 0; k < m_args.commandLine.size(); ++k) {
            if (m_args.commandLine[k].rfind("--resume-", 0) == 0) {
                if (m_args.commandLine[k].find('=') == std::string::npos) ++k;  // its value
                continue;
            }
            argv.push_back(m_args.commandLine[k]);
        }
        for (const std::string& extra : {std::string("--resume-from"), std::to_string(m_graph + 1), std::string("--resume-failed"),
                                         std::to_string(failed), std::string("--resume-worst"), std::to_string(worst)})
            argv.push_back(extra);
        std::vector<char*> pointers;
        for (std::string& a : argv) pointers.push_back(a.data());
        pointers.push_back(nullptr);
        ::execv("/proc/self/exe", pointers.data());
        std::fprintf(stderr, "error: cannot go on with the rest of the batch: %s\n", std::strerror(errno));
        std::_Exit(kSystem);
    }

    const RenderArgs& m_args;
    const std::vector<Job>& m_batch;
    const bool m_progress;
    const size_t m_jobs;
    ImageWriter& m_writer;
    std::thread m_thread;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_quit = false, m_running = false;
    size_t m_graph = 0;
    int m_failed = 0, m_worst = 0;
    std::chrono::steady_clock::time_point m_deadline;
};

// Each of `texts` through `parse` (which says why it refuses one) into `out`; false, having said
// why, at the first it refuses.
template <typename T>
bool parseEach(const std::vector<std::string>& texts, std::optional<T> (*parse)(const std::string&, std::string*),
               std::vector<T>& out) {
    for (const std::string& text : texts) {
        std::string error;
        std::optional<T> parsed = parse(text, &error);
        if (!parsed) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return false;
        }
        out.push_back(std::move(*parsed));
    }
    return true;
}

}  // namespace

int runRender(const RenderArgs& args) {
    const bool toFile = isImagePath(args.output);
    if (toFile && (args.graphs.size() != 1 || args.variations > 1)) {
        std::fprintf(stderr, "error: -o %s names one image, but %zu graphs and %d variations were given; give a folder\n",
                     args.output.c_str(), args.graphs.size(), std::max(args.variations, 1));
        return kUsage;
    }
    if (args.variations < 0) {
        std::fprintf(stderr, "error: --variations must be positive, got %d\n", args.variations);
        return kUsage;
    }
    if (args.size < 1 || args.size > 8192) {
        std::fprintf(stderr, "error: --size must be between 1 and 8192\n");
        return kUsage;
    }
    if (!args.vary.empty() && args.variations <= 0) {
        std::fprintf(stderr, "error: --vary names inputs for --variations N, which is not given\n");
        return kUsage;
    }
    std::vector<graph::VaryInput> vary;
    std::vector<graph::Override> overrides;
    if (!parseEach(args.vary, graph::parseVaryInput, vary) || !parseEach(args.overrides, graph::parseOverride, overrides))
        return kUsage;
    std::optional<std::pair<long, long>> frames;
    if (!args.frames.empty()) {
        frames = parseFrames(args.frames);
        if (!frames || !(args.fps > 0.0) || !std::isfinite(args.fps)) {
            std::fprintf(stderr, "error: --frames must be A:B with 0 <= A <= B (e.g. 0:119) and --fps positive, got %s at %g fps\n",
                         args.frames.c_str(), args.fps);
            return kUsage;
        }
        if (toFile && frames->second > frames->first) {
            std::fprintf(stderr, "error: -o %s names one image, but --frames %s makes several; give a folder\n", args.output.c_str(),
                         args.frames.c_str());
            return kUsage;
        }
    }
    graph::Sweep sweep;
    if (!args.sweep.empty()) {
        std::ifstream in(args.sweep, std::ios::binary);
        if (!in) {
            std::fprintf(stderr, "%s: error: cannot open the sweep file\n", args.sweep.c_str());
            return kInvalid;
        }
        std::stringstream text;
        text << in.rdbuf();
        std::vector<graph::Diagnostic> problems;
        sweep = graph::parseSweep(text.str(), args.sweep, problems);
        for (const graph::Diagnostic& d : problems) std::fprintf(stderr, "%s\n", d.format().c_str());
        if (graph::hasErrors(problems)) return kInvalid;
        for (const graph::Override& o : sweep.points.front())
            for (const graph::Override& set : overrides)
                if (set.node == o.node && set.name == o.name) {
                    std::fprintf(stderr, "error: --set %s and the sweep %s both give %s.%s; give it in one of them\n",
                                 set.text.c_str(), args.sweep.c_str(), o.node.c_str(), o.name.c_str());
                    return kUsage;
                }
        if (toFile && sweep.points.size() > 1) {
            std::fprintf(stderr, "error: -o %s names one image, but the sweep has %zu points; give a folder\n", args.output.c_str(),
                         sweep.points.size());
            return kUsage;
        }
    }
    const std::vector<Job> batch = expandJobs(args, toFile, args.sweep.empty() ? nullptr : &sweep, frames);
    std::string shardError;
    const std::optional<Shard> shard = parseShard(args.shard, &shardError);
    if (!shard) {
        std::fprintf(stderr, "error: %s\n", shardError.c_str());
        return kUsage;
    }
    if (args.samples < 1 || (args.samples & (args.samples - 1)) != 0) {
        std::fprintf(stderr, "error: --samples must be a power of two (1 for none, 2, 4, 8, ...), got %d\n", args.samples);
        return kUsage;
    }
    // Two graphs with one file name would write one image: say so before rendering anything.
    if (!toFile) {
        std::map<fs::path, std::string> writers;
        for (const Job& job : batch) {
            auto [it, fresh] = writers.emplace(job.target, job.file);
            if (!fresh) {
                std::fprintf(stderr, "error: %s and %s would both be written to %s; render them into separate folders\n",
                             it->second.c_str(), job.file.c_str(), job.target.string().c_str());
                return kUsage;
            }
        }
    }
    if (!toFile) {
        std::error_code ec;
        fs::create_directories(args.output, ec);
        if (ec) {
            std::fprintf(stderr, "error: cannot create folder %s: %s\n", args.output.c_str(), ec.message().c_str());
            return kSystem;
        }
    }
    Manifest manifest;
    if (args.manifest != "none") {
        const fs::path folder = toFile ? fs::absolute(args.output).parent_path() : fs::path(args.output);
        const fs::path path = args.manifest.empty() ? manifestPath(folder, shard->index, shard->count) : fs::path(args.manifest);
        std::string error;
        if (!manifest.open(path, &error)) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return kSystem;
        }
    }
    std::string error;
    auto context = render::EglContext::create(&error);
    if (!context) {
        std::fprintf(stderr, "error: no headless GL context: %s\n", error.c_str());
        return kSystem;
    }
    render::Renderer renderer;
    if (args.samples > render::Renderer::maxSamples() && args.resume.from == 0)
        std::fprintf(stderr, "warning: --samples %d is clamped to %d, this GL's maximum\n", args.samples,
                     render::Renderer::maxSamples());
    const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
    int worst = args.resume.worst, failed = args.resume.failed;
    size_t jobs = 0;  // this shard's
    for (size_t i = 0; i < batch.size(); ++i) jobs += shard->takes(i);
    size_t skipped = 0, rendered = 0;
    const auto batchStart = std::chrono::steady_clock::now();
    ImageWriter writer(args.encodeThreads >= 0 ? static_cast<unsigned>(args.encodeThreads) : ImageWriter::defaultThreads());
    Watchdog watchdog(args, batch, progress, jobs, writer);
    for (size_t i = args.resume.from; i < batch.size(); ++i) {
        if (!shard->takes(i)) continue;
        const Job& job = batch[i];
        const std::string& file = job.file;
        const fs::path& target = job.target;
        std::error_code ec;
        if (args.skipExisting && fs::exists(target, ec)) {
            // Complete: an image is renamed into place only once it is whole.
            ++skipped;
            if (!args.quiet) std::printf("%s -> %s (exists, skipped)\n", file.c_str(), target.string().c_str());
            continue;
        }
        if (progress) std::fprintf(stderr, "\r\033[K%s", progressLine(i / shard->count, jobs, rendered, batchStart, file).c_str());
        int code = kSystem;
        std::vector<graph::SampledValue> sampled;
        render::Image image;
        Timings timings;
        watchdog.start(i, failed, worst);
        // One graph's failure of the system kind (memory) fails that graph, not the batch.
        try {
            code = renderOne(job, args, overrides, vary, sweep, renderer, &sampled, &image, &timings);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s%s: error: %s\n", progress ? "\r\033[K" : "", file.c_str(), e.what());
        }
        watchdog.stop();
        if (progress) std::fprintf(stderr, "\r\033[K");
        ++rendered;
        if (code != kOk) {
            ++failed;
            worst = std::max(worst, code);
            continue;
        }
        // Encoded while the next job draws; its manifest line follows the image into place.
        const auto encodeStarted = std::chrono::steady_clock::now();
        writer.write(target.string(), std::move(image),
                     [&, sampled = std::move(sampled), timings, encodeStarted](bool written, const std::string& writeError) mutable {
                         const char* clear = progress ? "\r\033[K" : "";
                         if (!written) {
                             std::fprintf(stderr, "%s%s: error: %s\n", clear, job.file.c_str(), writeError.c_str());
                             return static_cast<int>(kSystem);
                         }
                         timings.encode = secondsSince(encodeStarted);
                         std::string manifestError;
                         if (manifest.isOpen() && !manifest.add(manifestLine(job, args, sweep, sampled, timings), &manifestError)) {
                             std::fprintf(stderr, "%s%s: error: %s\n", clear, job.file.c_str(), manifestError.c_str());
                             return static_cast<int>(kSystem);
                         }
                         if (!args.quiet) {
                             if (progress) std::fprintf(stderr, "%s", clear);
                             std::printf("%s -> %s\n", job.file.c_str(), job.target.string().c_str());
                         }
                         return static_cast<int>(kOk);
                     });
    }
    writer.drain();
    failed += writer.failed();
    worst = std::max(worst, writer.worst());
    if (failed) std::fprintf(stderr, "%d of %zu %s failed\n", failed, jobs, batch.size() > args.graphs.size() ? "images" : "graphs");
    if (skipped && !args.quiet) std::printf("%zu of %zu images existed already and were skipped\n", skipped, jobs);
    return worst;
}

}  // namespace cli
