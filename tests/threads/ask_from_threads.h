#pragma once
// The pattern of every test here: ask the same questions from one thread and from several
// at once, and require exactly the same answers.

#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace mpm::test {

/// answers[t][i] = ask(i) as thread t of `threads` got it. All threads run at once, each
/// over every question, starting at a different place so that the same question is asked
/// from several threads at about the same time.
template <typename Answer>
std::vector<std::vector<Answer>> askFromThreads(int threads, std::size_t questions,
                                                const std::function<Answer(std::size_t)>& ask) {
  std::vector<std::vector<Answer>> answers(threads, std::vector<Answer>(questions));
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      for (std::size_t k = 0; k < questions; ++k) {
        const std::size_t i = (k + t * questions / threads) % questions;
        answers[t][i] = ask(i);
      }
    });
  }
  for (auto& w : workers) w.join();
  return answers;
}

/// ask(i) for every i, in order, on this thread.
template <typename Answer>
std::vector<Answer> askFromOneThread(std::size_t questions,
                                     const std::function<Answer(std::size_t)>& ask) {
  std::vector<Answer> answers;
  for (std::size_t i = 0; i < questions; ++i) answers.push_back(ask(i));
  return answers;
}

constexpr int kThreadCounts[] = {2, 8};

}  // namespace mpm::test
