#include "uart.h"

namespace cranelab::firmware::stm32f4 {

using namespace usart_bits;

void InterruptUart::start(std::uint32_t brr, int irq, std::uint8_t priority) {
  usart_.CR1() = 0;
  usart_.BRR() = brr;
  usart_.CR2() = 0;  // 1 stop bit
  usart_.CR3() = 0;  // no flow control
  usart_.CR1() = kCr1Ue | kCr1Te | kCr1Re | kCr1Rxneie;
  nvic::priority(irq, priority);
  nvic::enable(irq);
}

std::size_t InterruptUart::read(std::uint8_t* out, std::size_t capacity) {
  std::uint32_t tail = rx_.tail.load(std::memory_order_relaxed);
  const std::uint32_t head = rx_.head.load(std::memory_order_acquire);
  std::size_t n = 0;
  while (tail != head && n < capacity) out[n++] = rx_.bytes[tail++ % sizeof rx_.bytes];
  rx_.tail.store(tail, std::memory_order_release);
  return n;
}

bool InterruptUart::send(const std::uint8_t* bytes, std::size_t n) {
  if (tx_.free() < n) return false;
  std::uint32_t head = tx_.head.load(std::memory_order_relaxed);
  for (std::size_t i = 0; i < n; ++i) tx_.bytes[head++ % sizeof tx_.bytes] = bytes[i];
  tx_.head.store(head, std::memory_order_release);
  if (!tx_interrupt_) {
    pumpTx();
    return true;
  }
  CriticalSection lock;
  usart_.CR1() = usart_.CR1() | kCr1Txeie;
  return true;
}

void InterruptUart::write(const char* text) {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  while (!send(reinterpret_cast<const std::uint8_t*>(text), n)) {
    if (!tx_interrupt_) pumpTx();
  }
}

void InterruptUart::pumpTx() {
  std::uint32_t tail = tx_.tail.load(std::memory_order_relaxed);
  const std::uint32_t head = tx_.head.load(std::memory_order_acquire);
  while (tail != head && (usart_.SR() & kSrTxe)) usart_.DR() = tx_.bytes[tail++ % sizeof tx_.bytes];
  tx_.tail.store(tail, std::memory_order_release);
}

bool InterruptUart::onInterrupt() {
  bool delimiter = false;
  const std::uint32_t sr = usart_.SR();
  if (sr & (kSrRxne | kSrOre)) {
    const auto byte = static_cast<std::uint8_t>(usart_.DR());  // also clears ORE
    if (sr & kSrOre) rx_overruns_ = rx_overruns_ + 1;
    if (sr & kSrRxne) {
      if (rx_.free() == 0) {
        rx_overflows_ = rx_overflows_ + 1;
      } else {
        const std::uint32_t head = rx_.head.load(std::memory_order_relaxed);
        rx_.bytes[head % sizeof rx_.bytes] = byte;
        rx_.head.store(head + 1, std::memory_order_release);
        delimiter = byte == 0x00;
      }
    }
  }
  if ((sr & kSrTxe) && (usart_.CR1() & kCr1Txeie)) {
    const std::uint32_t tail = tx_.tail.load(std::memory_order_relaxed);
    if (tail == tx_.head.load(std::memory_order_acquire)) {
      usart_.CR1() = usart_.CR1() & ~kCr1Txeie;
    } else {
      usart_.DR() = tx_.bytes[tail % sizeof tx_.bytes];
      tx_.tail.store(tail + 1, std::memory_order_release);
    }
  }
  return delimiter;
}

}  // namespace cranelab::firmware::stm32f4
