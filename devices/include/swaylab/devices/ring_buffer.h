#pragma once
// Bounded ring buffer between a device worker thread and its consumer (liblsl-style): when full, the
// oldest block is dropped and counted. push() and pull() hold one short lock; nothing blocks.
#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "swaylab/devices/sample_block.h"

namespace swaylab {

class BlockRingBuffer {
  public:
    explicit BlockRingBuffer(std::size_t capacityBlocks);
    /// Producer side. Never blocks for longer than a move; drops the oldest block when full.
    void push(SampleBlock&& b);
    /// Consumer side: takes everything that is there now (possibly nothing). Non-blocking.
    std::vector<SampleBlock> pullAll();
    std::size_t capacity() const { return capacity_; }
    std::size_t size() const;
    /// Blocks and plate samples dropped because the consumer was too slow (since construction).
    std::uint64_t droppedBlocks() const { return droppedBlocks_.load(std::memory_order_relaxed); }
    std::uint64_t droppedSamples() const { return droppedSamples_.load(std::memory_order_relaxed); }
    std::uint64_t pushedBlocks() const { return pushed_.load(std::memory_order_relaxed); }

  private:
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<SampleBlock> blocks_;
    std::atomic<std::uint64_t> droppedBlocks_{0}, droppedSamples_{0}, pushed_{0};
};

}  // namespace swaylab
