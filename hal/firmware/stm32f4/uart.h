#pragma once
// An interrupt-driven USART (STM32F4 USART1-6): a receive ring filled by the interrupt, a
// transmit ring drained by it. send() queues a whole frame or nothing, so the device core
// drops a frame rather than tears one (docs/serial-protocol.md 8). One producer and one
// consumer per ring (the main loop and the interrupt): no lock, only ordered indices.
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "registers.h"

namespace cranelab::firmware::stm32f4 {

template <std::size_t N>
struct ByteRing {
  static_assert((N & (N - 1)) == 0, "a power of two");
  std::uint8_t bytes[N];
  std::atomic<std::uint32_t> head{0};  ///< written by the producer
  std::atomic<std::uint32_t> tail{0};  ///< written by the consumer
  std::size_t used() const {
    return head.load(std::memory_order_acquire) - tail.load(std::memory_order_acquire);
  }
  std::size_t free() const { return N - used(); }
};

class InterruptUart {
 public:
  /// tx_interrupt false: the transmit ring is drained by pumpTx() from the main loop only
  /// (QEMU's STM32 USART model raises no TXE interrupt; it sends each byte at once).
  explicit InterruptUart(std::uintptr_t base, bool tx_interrupt = true)
      : usart_{base}, tx_interrupt_(tx_interrupt) {}
  /// 8N1, receiver and transmitter on, the receive interrupt enabled. brr: the baud divider
  /// for the peripheral clock (brrFor()).
  void start(std::uint32_t brr, int irq, std::uint8_t priority);
  /// USARTDIV with 16x oversampling, rounded: clock / baud in 1/16 steps.
  static constexpr std::uint32_t brrFor(std::uint32_t clock_hz, std::uint32_t baud) {
    return (clock_hz + baud / 2) / baud;
  }
  std::size_t read(std::uint8_t* out, std::size_t capacity);
  bool send(const std::uint8_t* bytes, std::size_t n);
  /// Blocking write for a log line: waits for room (never used for the protocol UART).
  void write(const char* text);
  /// The USART's interrupt. Returns true when a 0x00 (a frame delimiter) was received.
  bool onInterrupt();
  /// Moves bytes from the transmit ring into the USART while it has room (polled mode).
  void pumpTx();

  std::uint32_t rxOverflows() const { return rx_overflows_; }
  std::uint32_t rxOverruns() const { return rx_overruns_; }

 private:
  Usart usart_;
  bool tx_interrupt_;
  ByteRing<1024> rx_;
  ByteRing<2048> tx_;
  volatile std::uint32_t rx_overflows_ = 0;  ///< bytes lost: the ring was full
  volatile std::uint32_t rx_overruns_ = 0;   ///< bytes lost: the interrupt came too late
};

}  // namespace cranelab::firmware::stm32f4
