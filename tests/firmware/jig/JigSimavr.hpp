// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file JigSimavr.hpp
/// The jig firmware's real ELF on an emulated ATmega2560 (libsimavr): bytes go in through USART0 at the line rate,
/// and every STEP/DIR/LED/ENABLE pin edge, every reply byte and every compare-match of Timers 1, 3 and 4 is recorded
/// with its CPU cycle. The emulation runs as fast as the host can (no sleeping); an idle firmware (AVR `sleep`)
/// costs nothing.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace rimu::test::jig {

/// CPU clock of the jig, Hz.
inline constexpr uint32_t kCpuHz = 16000000U;
/// Cycles between two bytes fed to the emulated USART0. The line is 57600 baud 8N1 (2778 cycles per byte), but
/// simavr's USART model delivers a received byte only every 11 bit times of the firmware's 58824 baud (2992 cycles),
/// and its 64-byte FIFO would overflow during a long sequence: the harness feeds slightly slower than the model.
inline constexpr uint64_t kCyclesPerByte = 3000U;

/// Recorded pins (Arduino Mega numbering in the comments).
enum class Pin : uint8_t {
    BaseStep = 0,  ///< 24, PA2
    BaseDir,       ///< 22, PA0
    TopStep,       ///< 7, PH4
    TopDir,        ///< 6, PH3
    AccelLed,      ///< 13, PB7
    MovingLed,     ///< 23, PA1
    BaseLockLed,   ///< 25, PA3
    BaseEnable,    ///< 5, PE3 (active low)
    TopEnable,     ///< 12, PB6 (active low)
    Count
};

/// The compare timers of the firmware.
enum class CompareTimer : uint8_t {
    Base = 0,  ///< Timer 1 compare A
    Top,       ///< Timer 3 compare A
    Ramp,      ///< Timer 4 compare A (ramp ticks) and B (command starts, end)
    Count
};

/// A pin change.
struct Edge {
    uint64_t cycle = 0;  ///< CPU cycle of the writing instruction
    bool high = false;   ///< new level
};

/// A byte the firmware sent.
struct ReplyByte {
    uint64_t cycle = 0;  ///< CPU cycle it was written to UDR0
    uint8_t value = 0;   ///< the byte
};

/// @brief One emulated jig board running a firmware ELF.
class JigSimavr {
public:
    /// @brief Loads `elfPath` on a fresh ATmega2560 at 16 MHz.
    /// @param elfPath firmware ELF
    /// @param error receives the reason on failure
    /// @return the board, or null
    static std::unique_ptr<JigSimavr> load(const std::string& elfPath, std::string* error);
    ~JigSimavr();
    JigSimavr(const JigSimavr&) = delete;
    JigSimavr& operator=(const JigSimavr&) = delete;

    /// @brief Current CPU cycle.
    uint64_t cycle() const;
    /// @brief Appends bytes to the host→jig line; they arrive one per kCyclesPerByte.
    void send(const std::vector<uint8_t>& bytes);
    /// @brief True when every byte passed to `send()` has been delivered to the USART.
    bool inputDrained() const;
    /// @brief Cycle at which the last queued byte was (or will be) delivered.
    uint64_t inputDoneCycle() const { return m_inputDoneCycle; }
    /// @brief Runs the CPU for `cycles`.
    /// @return false if the CPU crashed or stopped
    bool run(uint64_t cycles);
    /// @brief Runs until `done()` holds (checked every `step` cycles) or `maxCycles` have passed.
    /// @return true when `done()` held
    template <typename Pred>
    bool runUntil(Pred done, uint64_t maxCycles, uint64_t step = 16000U) {
        const uint64_t end = cycle() + maxCycles;
        while (!done()) {
            if (cycle() >= end || !run(step)) {
                return false;
            }
        }
        return true;
    }

    /// @brief Edges of `pin` since the start (or `clearRecords()`).
    const std::vector<Edge>& edges(Pin pin) const { return m_edges[static_cast<size_t>(pin)]; }
    /// @brief Present level of `pin`.
    bool level(Pin pin) const { return m_levels[static_cast<size_t>(pin)]; }
    /// @brief Exact cycles of the compare matches of `timer` (the cycle the counter passed OCRnA, as the timer
    /// hardware sets the flag, not the instruction boundary at which the emulator noticed it).
    const std::vector<uint64_t>& compares(CompareTimer timer) const { return m_compares[static_cast<size_t>(timer)]; }
    /// @brief Reply bytes.
    const std::vector<ReplyByte>& replies() const { return m_replies; }
    /// @brief Forgets the recorded edges, compares and replies (levels are kept).
    void clearRecords();

    /// @brief SRAM address of a data symbol of the ELF (e.g. `rimu_jig_diagnostics`).
    std::optional<uint16_t> dataSymbol(const std::string& name) const;
    /// @brief Reads SRAM.
    uint8_t sram(uint16_t address) const;
    /// @brief Reads a little-endian 16-bit SRAM value.
    uint16_t sram16(uint16_t address) const { return uint16_t(sram(address) | (sram(uint16_t(address + 1U)) << 8U)); }

private:
    struct PinHook;
    struct CompareHook;
    JigSimavr() = default;
    static void pinChanged(avr_irq_t* irq, uint32_t value, void* param);
    static void compareRaised(avr_irq_t* irq, uint32_t value, void* param);
    static void uartOut(avr_irq_t* irq, uint32_t value, void* param);
    static uint64_t feedByte(avr_t* avr, uint64_t when, void* param);
    uint16_t currentCounter(uint16_t tcntLow);

    avr_t* m_avr = nullptr;
    avr_irq_t* m_uartIn = nullptr;
    std::vector<std::unique_ptr<PinHook>> m_pinHooks;
    std::vector<std::unique_ptr<CompareHook>> m_compareHooks;
    std::vector<Edge> m_edges[static_cast<size_t>(Pin::Count)];
    bool m_levels[static_cast<size_t>(Pin::Count)] = {};
    std::vector<uint64_t> m_compares[static_cast<size_t>(CompareTimer::Count)];
    std::vector<ReplyByte> m_replies;
    std::vector<uint8_t> m_input;
    size_t m_inputNext = 0;
    bool m_feeding = false;
    uint64_t m_inputDoneCycle = 0;
    std::vector<std::pair<std::string, uint32_t>> m_symbols;
};

}  // namespace rimu::test::jig
