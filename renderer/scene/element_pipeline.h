// The hand-over of the elements of "objects" from the reader to the handler (json_document.cpp).
// Internal to scene/.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/parallel.h"
#include "scene/json_node.h"

namespace penumbra {

// Hands the elements of "objects" to the handler in order while the reader goes on parsing: on a
// second thread when the thread limit allows one, in batches of kBatch trees in a ring of
// kBatches, so the two threads meet once per batch (and the trees keep their memory); else at
// once, on the reader's thread. Either way the handler runs on one thread only. The consumer's
// first SceneError is deferred (a key after "objects" may yet make the read buffered); once one
// happened no further element is delivered.
class ElementPipeline {
  public:
    using Deliver = std::function<void(JsonTree& tree, size_t index)>;

    ElementPipeline(Deliver deliver, const std::string& file, std::string_view text)
        : deliver_(std::move(deliver)), threaded_(activeThreadLimit() >= 2) {
        batches_.resize(threaded_ ? kBatches : 1);
        for (Batch& b : batches_) {
            b.trees.resize(threaded_ ? kBatch : 1);
            b.indices.resize(b.trees.size());
            for (JsonTree& t : b.trees) {
                t.file = &file;
                t.fileText = text;
                t.rootPath = "/objects";
            }
        }
        for (size_t i = 1; i < batches_.size(); ++i) free_.push_back(i);
    }
    ~ElementPipeline() { stop(); }

    bool failed() const { return failed_.load(std::memory_order_relaxed); }

    // The tree for element `index`, to be filled and then commit()ed.
    JsonTree& next(size_t index) {
        Batch& b = batches_[current_];
        b.indices[b.count] = index;
        JsonTree& tree = b.trees[b.count];
        tree.rootIndex = index;
        return tree;
    }
    void commit() {
        Batch& b = batches_[current_];
        if (!threaded_) {
            run(b.trees[0], b.indices[0]);
            return;
        }
        if (++b.count == kBatch) publish();
    }
    // After the parse: every element delivered; rethrows what is not a SceneError.
    void finish() {
        if (threaded_ && batches_[current_].count > 0) publish();
        stop();
        if (fatal_) std::rethrow_exception(fatal_);
    }
    std::exception_ptr deferred() const { return deferred_; }

  private:
    static constexpr size_t kBatch = 256, kBatches = 4;
    struct Batch {
        std::vector<JsonTree> trees;
        std::vector<size_t> indices;
        size_t count = 0;
    };

    void run(JsonTree& tree, size_t index) {
        if (failed()) return;
        try {
            deliver_(tree, index);
        } catch (const SceneError&) {
            deferred_ = std::current_exception();
            failed_ = true;
        } catch (...) {
            fatal_ = std::current_exception();
            failed_ = true;
        }
    }
    void publish() {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.push_back(current_);
        if (!consumer_.joinable()) consumer_ = std::thread([this] { consume(); });
        changed_.notify_all();
        changed_.wait(lock, [&] { return !free_.empty(); });
        current_ = free_.front();
        free_.pop_front();
    }
    void consume() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            changed_.wait(lock, [&] { return !ready_.empty() || done_; });
            if (ready_.empty()) return;
            const size_t i = ready_.front();
            ready_.pop_front();
            lock.unlock();
            Batch& b = batches_[i];
            for (size_t k = 0; k < b.count; ++k) run(b.trees[k], b.indices[k]);
            b.count = 0;
            lock.lock();
            free_.push_back(i);
            changed_.notify_all();
        }
    }
    void stop() {
        if (!consumer_.joinable()) return;  // publish() starts the consumer: nothing is waiting
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        changed_.notify_all();
        consumer_.join();
    }
    Deliver deliver_;
    bool threaded_;
    std::vector<Batch> batches_;
    size_t current_ = 0;
    std::deque<size_t> ready_, free_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::thread consumer_;
    bool done_ = false;
    std::atomic<bool> failed_{false};
    std::exception_ptr deferred_, fatal_;
};

}  // namespace penumbra
