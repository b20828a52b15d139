// SPDX-License-Identifier: Apache-2.0
#include "JigSimavr.hpp"

#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_interrupts.h>
#include <sim_irq.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace rimu::test::jig {

namespace {

struct PinSpec {
    char port;
    uint8_t bit;
};

constexpr PinSpec kPins[static_cast<size_t>(Pin::Count)] = {
    {'A', 2}, {'A', 0}, {'H', 4}, {'H', 3}, {'B', 7}, {'A', 1}, {'A', 3}, {'E', 3}, {'B', 6},
};

struct CompareSpec {
    CompareTimer timer;  // where the compares are recorded
    uint8_t vector;      // compare vector number
    uint16_t tcntLow;    // data address of TCNTnL
    uint16_t ocrLow;     // data address of OCRnxL
    uint16_t timsk;      // data address of TIMSKn
    uint8_t enable;      // OCIEnx bit mask
};

// Timer 1 compare A (base), Timer 3 compare A (top), Timer 4 compare A (ramp ticks) and B (command starts, end).
constexpr CompareSpec kCompares[] = {
    {CompareTimer::Base, 17, 0x84, 0x88, 0x6F, 0x02},
    {CompareTimer::Top, 32, 0x94, 0x98, 0x71, 0x02},
    {CompareTimer::Ramp, 42, 0xA4, 0xA8, 0x72, 0x02},
    {CompareTimer::Ramp, 43, 0xA4, 0xAA, 0x72, 0x04},
};

}  // namespace

struct JigSimavr::PinHook {
    JigSimavr* self;
    Pin pin;
};

struct JigSimavr::CompareHook {
    JigSimavr* self;
    size_t spec;
};

std::unique_ptr<JigSimavr> JigSimavr::load(const std::string& elfPath, std::string* error) {
    auto fail = [&](const std::string& why) -> std::unique_ptr<JigSimavr> {
        if (error != nullptr) {
            *error = why;
        }
        return nullptr;
    };
    elf_firmware_t firmware;
    std::memset(&firmware, 0, sizeof(firmware));
    if (elf_read_firmware(elfPath.c_str(), &firmware) != 0) {
        return fail("cannot read the ELF " + elfPath);
    }
    std::unique_ptr<JigSimavr> sim(new JigSimavr());
    sim->m_avr = avr_make_mcu_by_name("atmega2560");
    if (sim->m_avr == nullptr) {
        return fail("simavr has no atmega2560 core");
    }
    avr_t* avr = sim->m_avr;
    avr_init(avr);
    avr->log = LOG_ERROR;
    // simavr's default sleep callback waits in real time; the tests want the emulation as fast as possible.
    avr->sleep = [](avr_t*, avr_cycle_count_t) {};
    firmware.frequency = kCpuHz;
    avr_load_firmware(avr, &firmware);
    avr->frequency = kCpuHz;
#if ELF_SYMBOLS
    for (uint32_t i = 0; i < firmware.symbolcount; ++i) {
        if (firmware.symbol[i] != nullptr) {
            sim->m_symbols.emplace_back(std::string(firmware.symbol[i]->symbol), firmware.symbol[i]->addr);
            std::free(firmware.symbol[i]);  // NOLINT: simavr allocates them with malloc
        }
    }
    std::free(static_cast<void*>(firmware.symbol));
#endif
    std::free(firmware.flash);  // copied into the core by avr_load_firmware
    std::free(firmware.eeprom);
    std::free(firmware.fuse);
    std::free(firmware.lockbits);

    for (size_t p = 0; p < static_cast<size_t>(Pin::Count); ++p) {
        avr_irq_t* irq =
            avr_io_getirq(avr, static_cast<uint32_t>(AVR_IOCTL_IOPORT_GETIRQ(kPins[p].port)), kPins[p].bit);
        if (irq == nullptr) {
            return fail(std::string("no IRQ for port ") + kPins[p].port);
        }
        sim->m_pinHooks.push_back(std::make_unique<PinHook>(PinHook{sim.get(), static_cast<Pin>(p)}));
        avr_irq_register_notify(irq, &JigSimavr::pinChanged, sim->m_pinHooks.back().get());
    }
    for (size_t t = 0; t < sizeof(kCompares) / sizeof(kCompares[0]); ++t) {
        avr_irq_t* irq = avr_get_interrupt_irq(avr, kCompares[t].vector);
        if (irq == nullptr) {
            return fail("no interrupt IRQ for a timer");
        }
        sim->m_compareHooks.push_back(std::make_unique<CompareHook>(CompareHook{sim.get(), t}));
        avr_irq_register_notify(irq + AVR_INT_IRQ_PENDING, &JigSimavr::compareRaised, sim->m_compareHooks.back().get());
    }
    avr_irq_t* uartOut = avr_io_getirq(avr, static_cast<uint32_t>(AVR_IOCTL_UART_GETIRQ('0')), UART_IRQ_OUTPUT);
    sim->m_uartIn = avr_io_getirq(avr, static_cast<uint32_t>(AVR_IOCTL_UART_GETIRQ('0')), UART_IRQ_INPUT);
    if (uartOut == nullptr || sim->m_uartIn == nullptr) {
        return fail("no USART0 IRQs");
    }
    avr_irq_register_notify(uartOut, &JigSimavr::uartOut, sim.get());
    // The emulated UART would otherwise echo to stdio.
    uint32_t flags = 0;
    avr_ioctl(avr, static_cast<uint32_t>(AVR_IOCTL_UART_GET_FLAGS('0')), &flags);
    flags &= ~static_cast<uint32_t>(AVR_UART_FLAG_STDIO | AVR_UART_FLAG_POLL_SLEEP);
    avr_ioctl(avr, static_cast<uint32_t>(AVR_IOCTL_UART_SET_FLAGS('0')), &flags);
    return sim;
}

JigSimavr::~JigSimavr() {
    if (m_avr != nullptr) {
        avr_terminate(m_avr);
        std::free(m_avr);  // the core structure avr_make_mcu_by_name allocated (its IRQs stay: see simavr.supp)
    }
}

uint64_t JigSimavr::cycle() const { return m_avr->cycle; }

void JigSimavr::pinChanged(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    auto* hook = static_cast<PinHook*>(param);
    JigSimavr* self = hook->self;
    const size_t i = static_cast<size_t>(hook->pin);
    const bool high = value != 0U;
    if (high != self->m_levels[i]) {
        self->m_levels[i] = high;
        self->m_edges[i].push_back(Edge{self->m_avr->cycle, high});
    }
}

uint16_t JigSimavr::currentCounter(uint16_t tcntLow) {
    // Ask the timer model for TCNT at this cycle (its read hook), keeping the firmware's view of the registers.
    uint8_t* data = m_avr->data;
    const uint8_t savedLow = data[tcntLow];
    const uint8_t savedHigh = data[tcntLow + 1U];
    const auto& io = m_avr->io[AVR_DATA_TO_IO(tcntLow)];
    if (io.r.c != nullptr) {
        io.r.c(m_avr, tcntLow, io.r.param);
    }
    const uint16_t tcnt = uint16_t(data[tcntLow] | (data[tcntLow + 1U] << 8U));
    data[tcntLow] = savedLow;
    data[tcntLow + 1U] = savedHigh;
    return tcnt;
}

void JigSimavr::compareRaised(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    if (value == 0U) {
        return;
    }
    auto* hook = static_cast<CompareHook*>(param);
    JigSimavr* self = hook->self;
    const CompareSpec& spec = kCompares[hook->spec];
    const uint8_t* data = self->m_avr->data;
    if ((data[spec.timsk] & spec.enable) == 0U) {
        return;  // the flag is set with the interrupt disabled too: only the compares the firmware uses count
    }
    const uint16_t ocr = uint16_t(data[spec.ocrLow] | (data[spec.ocrLow + 1U] << 8U));
    const uint16_t tcnt = self->currentCounter(spec.tcntLow);
    // The flag is set when the counter goes from OCR to OCR + 1; the emulator notices it at the next instruction
    // boundary, a few cycles later.
    const uint16_t since = uint16_t(tcnt - uint16_t(ocr + 1U));
    auto& list = self->m_compares[static_cast<size_t>(spec.timer)];
    const uint64_t at = self->m_avr->cycle - since;
    // two channels of one timer may be noticed out of order within an instruction: keep the list sorted
    list.insert(std::upper_bound(list.begin(), list.end(), at), at);
}

void JigSimavr::uartOut(avr_irq_t* /*irq*/, uint32_t value, void* param) {
    auto* self = static_cast<JigSimavr*>(param);
    self->m_replies.push_back(ReplyByte{self->m_avr->cycle, static_cast<uint8_t>(value & 0xFFU)});
}

uint64_t JigSimavr::feedByte(avr_t* /*avr*/, uint64_t when, void* param) {
    auto* self = static_cast<JigSimavr*>(param);
    if (self->m_inputNext >= self->m_input.size()) {
        self->m_feeding = false;
        return 0;
    }
    avr_raise_irq(self->m_uartIn, self->m_input[self->m_inputNext++]);
    if (self->m_inputNext >= self->m_input.size()) {
        self->m_feeding = false;
        return 0;
    }
    return when + kCyclesPerByte;
}

void JigSimavr::send(const std::vector<uint8_t>& bytes) {
    m_input.insert(m_input.end(), bytes.begin(), bytes.end());
    const uint64_t pending = m_input.size() - m_inputNext;
    if (!m_feeding) {
        m_feeding = true;
        m_inputDoneCycle = cycle() + pending * kCyclesPerByte;
        avr_cycle_timer_register(m_avr, kCyclesPerByte, &JigSimavr::feedByte, this);
    } else {
        m_inputDoneCycle += bytes.size() * kCyclesPerByte;
    }
}

bool JigSimavr::inputDrained() const { return m_inputNext >= m_input.size(); }

bool JigSimavr::run(uint64_t cycles) {
    const uint64_t end = m_avr->cycle + cycles;
    while (m_avr->cycle < end) {
        const int state = avr_run(m_avr);
        if (state == cpu_Done || state == cpu_Crashed) {
            return false;
        }
    }
    return true;
}

void JigSimavr::clearRecords() {
    for (auto& e : m_edges) {
        e.clear();
    }
    for (auto& c : m_compares) {
        c.clear();
    }
    m_replies.clear();
}

std::optional<uint16_t> JigSimavr::dataSymbol(const std::string& name) const {
    for (const auto& [symbol, address] : m_symbols) {
        if (symbol == name && address >= 0x800000U) {
            return static_cast<uint16_t>(address - 0x800000U);
        }
    }
    return std::nullopt;
}

uint8_t JigSimavr::sram(uint16_t address) const { return m_avr->data[address]; }

}  // namespace rimu::test::jig
