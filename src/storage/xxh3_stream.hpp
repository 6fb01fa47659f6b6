#pragma once
// XXH3-64 over a stream of bytes, the storage module's checksum (the file guard, checkpoint log
// records, the checkpoint's state hash): libxxhash's state, owned.
#include <xxhash.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>

namespace bolt::detail
{
class Xxh3Stream
{
public:
    /// Throws std::bad_alloc when libxxhash cannot make its state.
    Xxh3Stream() : state_(XXH3_createState(), XXH3_freeState)
    {
        if (!state_ || XXH3_64bits_reset(state_.get()) == XXH_ERROR)
            throw std::bad_alloc();
    }
    /// False on libxxhash's error.
    bool update(const void *data, std::size_t bytes)
    {
        return XXH3_64bits_update(state_.get(), data, bytes) != XXH_ERROR;
    }
    std::uint64_t digest() const { return XXH3_64bits_digest(state_.get()); }

private:
    std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state_;
};
}  // namespace bolt::detail
