#include "cli/image_writer.h"

#include <algorithm>

#include "render/image_output.h"

namespace cli {

ImageWriter::ImageWriter(unsigned threads) {
    m_limit = threads + 1;
    for (unsigned i = 0; i < threads; ++i) m_threads.emplace_back([this] { run(); });
}

ImageWriter::~ImageWriter() {
    drain();
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_quit = true;
    }
    m_changed.notify_all();
    for (std::thread& t : m_threads) t.join();
}

unsigned ImageWriter::defaultThreads() {
    const unsigned cores = std::thread::hardware_concurrency();
    return std::clamp(cores > 1 ? cores - 1 : 1u, 1u, 4u);
}

void ImageWriter::write(std::string path, render::Image image, Done done) {
    if (m_threads.empty()) {
        Task task{std::move(path), std::move(image), std::move(done)};
        finish(task);
        return;
    }
    std::unique_lock<std::mutex> lock(m_mutex);
    // Bounded: a batch of large images must not pile up in memory faster than they are encoded.
    m_changed.wait(lock, [&] { return m_queue.size() + m_busy < m_limit; });
    m_queue.push_back(Task{std::move(path), std::move(image), std::move(done)});
    m_changed.notify_all();
}

void ImageWriter::drain() {
    std::unique_lock<std::mutex> lock(m_mutex);
    m_changed.wait(lock, [&] { return m_queue.empty() && m_busy == 0; });
}

int ImageWriter::failed() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_failed;
}

int ImageWriter::worst() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_worst;
}

void ImageWriter::run() {
    std::unique_lock<std::mutex> lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [&] { return m_quit || !m_queue.empty(); });
        if (m_queue.empty()) return;  // quitting, nothing left
        Task task = std::move(m_queue.front());
        m_queue.pop_front();
        ++m_busy;
        lock.unlock();
        finish(task);
        lock.lock();
        --m_busy;
        m_changed.notify_all();
    }
}

void ImageWriter::finish(Task& task) {
    std::string error;
    bool written = false;
    try {
        written = render::writeImage(task.path, task.image, &error);
    } catch (const std::exception& e) {  // memory for the encoded bytes: this image fails, not the batch
        error = e.what();
    }
    task.image = render::Image{};  // its memory back before the report
    int code = 0;
    {
        std::lock_guard<std::mutex> report(m_doneMutex);
        code = task.done(written, error);
    }
    if (code != 0) {
        std::lock_guard<std::mutex> lock(m_mutex);
        ++m_failed;
        m_worst = std::max(m_worst, code);
    }
}

}  // namespace cli
