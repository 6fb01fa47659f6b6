#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "bolt/util/peers.hpp"

namespace bolt
{
namespace
{
/// The mailboxes of every in-process rank.
struct Post
{
    std::mutex m;
    std::condition_variable cv;
    std::vector<std::deque<PeerMessage>> box;
};

class LocalPeers final : public Peers
{
public:
    LocalPeers(std::shared_ptr<Post> post, int rank) : post_(std::move(post)), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return static_cast<int>(post_->box.size()); }
    void send(int dest, int tag, Bytes bytes) override
    {
        sent_ += bytes.size();
        {
            std::lock_guard<std::mutex> lock(post_->m);
            post_->box.at(static_cast<std::size_t>(dest)).push_back(PeerMessage{rank_, tag, std::move(bytes)});
        }
        post_->cv.notify_all();
    }
    std::optional<PeerMessage> receive(double timeoutSeconds) override
    {
        std::unique_lock<std::mutex> lock(post_->m);
        auto &mine = post_->box[static_cast<std::size_t>(rank_)];
        if (!post_->cv.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] { return !mine.empty(); }))
            return std::nullopt;
        PeerMessage msg = std::move(mine.front());
        mine.pop_front();
        received_ += msg.bytes.size();
        return msg;
    }
    std::uint64_t bytesSent() const override { return sent_; }
    std::uint64_t bytesReceived() const override { return received_; }

private:
    std::shared_ptr<Post> post_;
    int rank_;
    std::uint64_t sent_ = 0, received_ = 0;
};
}  // namespace

std::vector<std::unique_ptr<Peers>> makeLocalPeers(int n)
{
    auto post = std::make_shared<Post>();
    post->box.resize(static_cast<std::size_t>(n));
    std::vector<std::unique_ptr<Peers>> ranks;
    for (int r = 0; r < n; ++r)
        ranks.push_back(std::make_unique<LocalPeers>(post, r));
    return ranks;
}
}  // namespace bolt
