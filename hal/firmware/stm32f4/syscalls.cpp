// The one system call newlib's malloc needs, _sbrk. The board firmware has no heap: the
// device core never allocates, so any allocation is a bug and fails (kHeapSize 0). The
// QEMU image gives its chip simulation a heap for its start-up allocations and then closes
// it (firmwareCloseHeap()), so an allocation in the running loop fails too.
#include <cerrno>
#include <cstddef>
#include <cstdint>

extern "C" {
extern char _heap_start;  // the linker script: end of .bss
extern char _heap_end;    // the linker script: bottom of the stack reserve

namespace {
char* g_break = &_heap_start;
bool g_heap_closed = false;
}  // namespace

void firmwareCloseHeap() {
  g_heap_closed = true;
}

void* _sbrk(std::ptrdiff_t increment) {
  if (g_heap_closed || increment < 0 || &_heap_end - g_break < increment) {
    errno = ENOMEM;
    return reinterpret_cast<void*>(-1);
  }
  char* const previous = g_break;
  g_break += increment;
  return previous;
}
}
