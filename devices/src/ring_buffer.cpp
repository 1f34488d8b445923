#include "swaylab/devices/ring_buffer.h"

namespace swaylab {

BlockRingBuffer::BlockRingBuffer(std::size_t capacityBlocks)
    : capacity_(capacityBlocks ? capacityBlocks : 1) {}

void BlockRingBuffer::push(SampleBlock&& b) {
    SampleBlock dropped;  // destroyed outside the lock
    bool drop = false;
    {
        std::lock_guard lock(mutex_);
        if (blocks_.size() >= capacity_) {
            dropped = std::move(blocks_.front());
            blocks_.pop_front();
            drop = true;
        }
        blocks_.push_back(std::move(b));
    }
    pushed_.fetch_add(1, std::memory_order_relaxed);
    if (drop) {
        droppedBlocks_.fetch_add(1, std::memory_order_relaxed);
        droppedSamples_.fetch_add(dropped.plateSamples(), std::memory_order_relaxed);
    }
}

std::vector<SampleBlock> BlockRingBuffer::pullAll() {
    std::deque<SampleBlock> taken;
    {
        std::lock_guard lock(mutex_);
        taken.swap(blocks_);
    }
    return {std::make_move_iterator(taken.begin()), std::make_move_iterator(taken.end())};
}

std::size_t BlockRingBuffer::size() const {
    std::lock_guard lock(mutex_);
    return blocks_.size();
}

}  // namespace swaylab
