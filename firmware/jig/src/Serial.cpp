// SPDX-License-Identifier: Apache-2.0
#include "Serial.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>

namespace rimu {
namespace firmware {
namespace jig {
namespace serial {

namespace {

constexpr uint8_t kRingSize = 64U;  // power of two
constexpr uint8_t kMask = kRingSize - 1U;
constexpr uint16_t kUbrr57600 = 16U;  // 16 MHz / (16 · 17) = 58824 baud (+2.1 %), as the Arduino core

uint8_t g_rx[kRingSize];
volatile uint8_t g_rxHead = 0;
volatile uint8_t g_rxTail = 0;
uint8_t g_tx[kRingSize];
volatile uint8_t g_txHead = 0;
volatile uint8_t g_txTail = 0;
volatile uint16_t g_rxOverflows = 0;

inline void barrier() { __asm__ __volatile__("" ::: "memory"); }

}  // namespace

void init() {
    UBRR0 = kUbrr57600;
    UCSR0A = 0;
    UCSR0C = uint8_t((1U << UCSZ01) | (1U << UCSZ00));  // 8 data bits, no parity, 1 stop bit
    UCSR0B = uint8_t((1U << RXEN0) | (1U << TXEN0) | (1U << RXCIE0));
}

bool available() { return g_rxHead != g_rxTail; }

bool read(uint8_t& byte) {
    const uint8_t head = g_rxHead;
    if (head == g_rxTail) {
        return false;
    }
    byte = g_rx[head & kMask];
    barrier();
    g_rxHead = uint8_t(head + 1U);
    return true;
}

bool tryWrite(const uint8_t* bytes, uint8_t length) {
    const uint8_t tail = g_txTail;
    if (uint8_t(kRingSize - uint8_t(tail - g_txHead)) < length) {
        return false;
    }
    for (uint8_t i = 0; i < length; ++i) {
        g_tx[uint8_t(tail + i) & kMask] = bytes[i];
    }
    barrier();
    g_txTail = uint8_t(tail + length);
    const uint8_t sreg = SREG;
    cli();
    UCSR0B = uint8_t(UCSR0B | (1U << UDRIE0));  // (re)start the transmitter interrupt
    SREG = sreg;
    return true;
}

void write(const uint8_t* bytes, uint8_t length) {
    while (length > 0U) {
        const uint8_t chunk = length > kRingSize ? kRingSize : length;
        while (!tryWrite(bytes, chunk)) {
        }
        bytes += chunk;
        length = uint8_t(length - chunk);
    }
}

uint16_t rxOverflows() {
    cli();
    const uint16_t n = g_rxOverflows;
    sei();
    return n;
}

}  // namespace serial
}  // namespace jig
}  // namespace firmware
}  // namespace rimu

using namespace rimu::firmware::jig::serial;

ISR(USART0_RX_vect) {
    const uint8_t status = UCSR0A;
    const uint8_t byte = UDR0;
    (void)status;
    const uint8_t tail = g_rxTail;
    if (uint8_t(tail - g_rxHead) >= kRingSize) {
        g_rxOverflows = uint16_t(g_rxOverflows + 1U);
        return;
    }
    g_rx[tail & kMask] = byte;
    barrier();
    g_rxTail = uint8_t(tail + 1U);
}

ISR(USART0_UDRE_vect) {
    const uint8_t head = g_txHead;
    if (head == g_txTail) {
        UCSR0B = uint8_t(UCSR0B & uint8_t(~(1U << UDRIE0)));
        return;
    }
    UDR0 = g_tx[head & kMask];
    g_txHead = uint8_t(head + 1U);
}
