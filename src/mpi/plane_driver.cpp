#include "mpi/plane_driver.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace diskcert::mpi {

namespace {

enum tag : int { ready = 1, result = 2, failed = 3, assign = 4 };

int rank_of() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int size_of() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void send_text(const std::string& text, int t) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, t, MPI_COMM_WORLD);
}

// Ranks 1..K-1: ask, compute, send back, until told -1.
void work(const std::function<std::string(int)>& tile) {
  send_text("", ready);
  for (;;) {
    int i = -1;
    MPI_Recv(&i, 1, MPI_INT, 0, assign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (i < 0) return;
    std::string text;
    try {
      text = tile(i);
    } catch (const std::exception& e) {
      send_text("tile " + std::to_string(i) + ": " + e.what(), failed);
      continue;
    }
    if (text.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
      send_text("tile " + std::to_string(i) + ": certificate larger than 2 GB", failed);
      continue;
    }
    send_text(text, result);
  }
}

// The state rank 0 shares between its dispatching main thread and its computing thread.
struct hand_out {
  int tiles = 0;
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;
  std::vector<std::optional<std::string>> texts;
  std::string error;

  int take() {
    if (stop) return -1;
    const int i = next++;
    return i < tiles ? i : -1;
  }
  void fail(const std::string& why) {
    std::lock_guard<std::mutex> g(m);
    if (error.empty()) error = why;
    stop = true;
  }
  void store(int i, std::string text) {
    std::lock_guard<std::mutex> g(m);
    texts[static_cast<size_t>(i)] = std::move(text);
  }
};

// Rank 0's main thread: answer every request until each other rank has been told to stop.
void dispatch(hand_out& h, int others) {
  std::vector<int> assigned(static_cast<size_t>(others) + 1, -1);
  while (others > 0) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int len = 0;
    MPI_Get_count(&st, MPI_CHAR, &len);
    std::string text(static_cast<size_t>(len), '\0');
    MPI_Recv(text.data(), len, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const size_t src = static_cast<size_t>(st.MPI_SOURCE);
    if (st.MPI_TAG == result && assigned[src] >= 0) h.store(assigned[src], std::move(text));
    if (st.MPI_TAG == failed) h.fail("rank " + std::to_string(src) + ", " + text);
    const int i = h.take();
    MPI_Send(&i, 1, MPI_INT, st.MPI_SOURCE, assign, MPI_COMM_WORLD);
    assigned[src] = i;
    if (i < 0) --others;
  }
}

}  // namespace

std::optional<std::vector<std::string>> drive_tiles(int tiles, const std::function<std::string(int)>& tile) {
  if (rank_of() != 0) {
    work(tile);
    return std::nullopt;
  }
  hand_out h;
  h.tiles = tiles;
  h.texts.resize(static_cast<size_t>(tiles));
  std::thread own([&] {
    for (int i = h.take(); i >= 0; i = h.take()) {
      try {
        h.store(i, tile(i));
      } catch (const std::exception& e) {
        h.fail("rank 0, tile " + std::to_string(i) + ": " + e.what());
      }
    }
  });
  dispatch(h, size_of() - 1);
  own.join();
  if (!h.error.empty()) throw std::runtime_error("MPI driver: " + h.error);
  std::vector<std::string> out;
  for (int i = 0; i < tiles; ++i) {
    if (!h.texts[static_cast<size_t>(i)]) throw std::runtime_error("MPI driver: tile " + std::to_string(i) + " never came back");
    out.push_back(std::move(*h.texts[static_cast<size_t>(i)]));
  }
  return out;
}

}  // namespace diskcert::mpi
