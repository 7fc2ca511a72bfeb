// Encodes a batch's images on threads of their own, so that the next image is drawn while the last
// is compressed (PNG encoding was 6-10% of the driver's time, serially). What follows a finished
// image (its manifest line, the "-> file" report) runs in `done`, one call at a time.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace cli {

class ImageWriter {
public:
    // Given whether the image was written and, if not, why; returns the image's exit code
    // (0 when all is well), which failed() and worst() count.
    using Done = std::function<int(bool written, const std::string& error)>;

    // `threads` encoders; write() waits while `threads` + 1 images are pending. With none, write()
    // encodes on the caller's thread before it returns (as batches did before).
    explicit ImageWriter(unsigned threads = defaultThreads());
    ~ImageWriter();
    ImageWriter(const ImageWriter&) = delete;
    ImageWriter& operator=(const ImageWriter&) = delete;

    // One fewer than the cores (the draw has the rest), at least one, at most four.
    static unsigned defaultThreads();

    void write(std::string path, render::Image image, Done done);
    // Returns once every image given so far is written and its `done` has returned.
    void drain();

    int failed() const;  // images whose `done` returned non-zero
    int worst() const;   // the largest code `done` returned

private:
    struct Task {
        std::string path;
        render::Image image;
        Done done;
    };
    void run();
    void finish(Task& task);  // encodes, reports; m_mutex not held

    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    std::deque<Task> m_queue;
    size_t m_busy = 0;  // tasks taken off the queue and not finished
    size_t m_limit = 2;
    bool m_quit = false;
    int m_failed = 0, m_worst = 0;
    std::mutex m_doneMutex;  // one `done` at a time: they write the manifest and the terminal
    std::vector<std::thread> m_threads;
};

}  // namespace cli
