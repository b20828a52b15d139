// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file JigProtocol.hpp
/// The serial protocol of the 2018 test jig (reference-hardware.md §1.2–§1.3), byte for byte, for both ends:
///
/// - host side: `encodeJigSequence()` ("Sc" + 8-byte commands + end marker), `encodeJigStart()` ("St") and the
///   incremental reply decoder `JigReplyDecoder` ('S'/'N'/'E' and the firmware's ASCII texts, as events with their
///   stream offsets);
/// - device side: `JigDeviceParser`, the firmware's `treatSerialIncome()` as an incremental parser over one fixed
///   buffer. It is used by the simulated jig and by our jig firmware.
///
/// The link is 57600 baud 8N1. Opening the port resets the Arduino through DTR: the host waits
/// `kJigResetDelayMs` after opening before it sends anything (MATLAB `pause(3)` + `flushinput`).
///
/// Compatibility and fixes. Every byte string that the lab's MATLAB scripts send (`createComVector.m` +
/// `com_jig.m`/`com_jig_rimu.m`: 'S','c', 8·n command bytes, `00 80 00 00 00 80 00 00`, 'S','t') parses exactly
/// as in the old firmware, with the same replies. The old firmware's defects are fixed where no valid MATLAB
/// input depends on them:
/// - more than 249 commands: the old firmware clamps its write index at byte 1999 and then never finds the end
///   marker (it stays in RECEIVING until reset). Here the sequence is rejected when its end marker arrives, with
///   the reply "Comandos demais\r\n"; the buffer is never overrun and nothing is loaded.
/// - "Sc" + end marker with no command: the old firmware loads it and runs undefined commands at "St". Here it is
///   rejected with "Lista vazia\r\n".
/// - a second "Sc" before "St" replaces the loaded sequence (the old firmware skipped its first command).
/// The end of a sequence is found exactly like the old firmware does it: the byte at position 8k+1 after "Sc" (the
/// high byte of a base speed) is 0x80, and 6 more bytes follow. The test compares bytes, never `== 0x8000`, so it
/// does not depend on the width of `int` (the §1.6 quirk 1); `motion::isEndMarkerSpeed()` is the int-width
/// independent test for an executor.
///
/// The added reply texts start with a letter that no other reply uses, so the MATLAB host only prints "Byte
/// received not recognize" for them, and `JigReplyDecoder` recognises them.

#include "rimu/core/motion/JigCommand.hpp"

#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

// ---------------------------------------------------------------------------------------------------------------
// Constants of §1.2–§1.3
// ---------------------------------------------------------------------------------------------------------------

/// Serial speed of the jig, baud (8N1).
constexpr uint32_t kJigBaud = 57600UL;
/// Time to wait after opening the port before sending (the Arduino resets on DTR), ms.
constexpr uint16_t kJigResetDelayMs = 3000U;
/// First header byte of every host message, 'S' (`UART_HEADER_1`).
constexpr uint8_t kJigHeader = 0x53U;
/// Second header byte of "load a sequence", 'c' (`UART_HEADER_COM`).
constexpr uint8_t kJigHeaderLoad = 0x63U;
/// Second header byte of "start", 't' (`UART_HEADER_START`).
constexpr uint8_t kJigHeaderStart = 0x74U;
/// The byte at position 8k+1 after "Sc" that starts the end marker (high byte of base speed −32768).
constexpr uint8_t kJigEndMarkerHighByte = 0x80U;
/// Bytes of the end marker `00 80 00 00 00 80 00 00`.
constexpr uint8_t kJigEndMarkerBytes = 8U;
/// Bytes of the two-byte headers "Sc" and "St".
constexpr uint8_t kJigHeaderBytes = 2U;
/// Reply at "St" when a sequence is loaded, 'S': the first command starts.
constexpr uint8_t kJigReplyStart = 0x53U;
/// Reply at the start of every further command, 'N'.
constexpr uint8_t kJigReplyNext = 0x4EU;
/// Reply at the end of the last command, 'E'.
constexpr uint8_t kJigReplyEnd = 0x45U;
/// Bytes of a "load" message with the maximum of 249 commands: 2 + 249·8 + 8 = 2002.
constexpr uint16_t kJigMaxSequenceBytes = 2002U;

/// @brief Bytes of a "load" message of `count` commands: 2 + 8·count + 8.
constexpr uint32_t jigSequenceBytes(uint16_t count) { return uint32_t(10U) + uint32_t(8U) * uint32_t(count); }

// ---------------------------------------------------------------------------------------------------------------
// Host side: encoder
// ---------------------------------------------------------------------------------------------------------------

/// Result code of `encodeJigSequence()`.
enum class JigEncodeStatus : uint8_t {
    Ok = 0,              ///< bytes written
    Empty,               ///< no command: the firmware would run undefined commands
    TooManyCommands,     ///< more than 249 commands
    EndMarkerCollision,  ///< a base speed with high byte 0x80 (ends the list early) or a top speed of −32768
    BufferTooSmall,      ///< `capacity` < jigSequenceBytes(count)
};

/// Result of `encodeJigSequence()`.
struct JigEncodeResult {
    JigEncodeStatus status = JigEncodeStatus::Ok;  ///< outcome. Default Ok
    uint16_t length = 0;                           ///< bytes written (0 unless Ok). Default 0
    uint16_t commandIndex = 0;                     ///< offending command for EndMarkerCollision. Default 0

    /// @brief True when the message was written.
    constexpr bool ok() const { return status == JigEncodeStatus::Ok; }
};

/// @brief Writes the "load a sequence" message: 'S','c', each command as 8 little-endian bytes
/// (`motion::encodeCommand`), then the end marker `00 80 00 00 00 80 00 00`. The bytes equal what MATLAB's
/// `com_jig_rimu.m` writes for the same command list.
///
/// Only what would make the jig parse or run something else than the list is refused (see JigEncodeStatus);
/// the limits of §1 (speeds, base travel, …) are checked by `motion::validateCommands()`.
/// @param commands command list (may be null when `count` is 0)
/// @param count number of commands, 1..249
/// @param out destination
/// @param capacity size of `out`, bytes; jigSequenceBytes(count) are needed
JigEncodeResult encodeJigSequence(const motion::JigCommand* commands, uint16_t count, uint8_t* out, uint16_t capacity);

/// @brief Writes the "start" message 'S','t'.
/// @param out destination
/// @param capacity size of `out`, bytes (2 needed)
/// @return bytes written: 2, or 0 when `capacity` < 2
uint8_t encodeJigStart(uint8_t* out, uint16_t capacity);

// ---------------------------------------------------------------------------------------------------------------
// Replies (both sides)
// ---------------------------------------------------------------------------------------------------------------

/// A reply of the jig: the three single bytes and the ASCII texts (all texts end with "\r\n", as `println` sends).
enum class JigReply : uint8_t {
    None = 0,         ///< nothing to send
    Start,            ///< 'S': "St" accepted, command 0 starts
    Next,             ///< 'N': the next command starts
    End,              ///< 'E': the last command ended
    HeaderError,      ///< "Header errado\r\n": a wrong header byte (old firmware)
    NotLoaded,        ///< "Comandos nao enviados\r\n": "St" without a loaded sequence (old firmware)
    TooManyCommands,  ///< "Comandos demais\r\n": more than 249 commands, sequence rejected (added)
    EmptySequence,    ///< "Lista vazia\r\n": "Sc" + end marker without a command, rejected (added)
    BaseLimit,        ///< "Base no limite\r\n": a command's base steps stopped at the travel limit (added)
    Unrecognised,     ///< host side only: bytes that are none of the above
};

/// @brief The bytes of a reply.
/// @param reply reply (None and Unrecognised have no bytes)
/// @param length receives the number of bytes
/// @return pointer to constant bytes (null for None and Unrecognised)
const uint8_t* jigReplyBytes(JigReply reply, uint8_t& length);

// ---------------------------------------------------------------------------------------------------------------
// Host side: reply decoder
// ---------------------------------------------------------------------------------------------------------------

/// One reply recognised in the byte stream from the jig.
struct JigReplyEvent {
    JigReply kind = JigReply::None;  ///< which reply (never None). Default None
    uint32_t offset = 0;             ///< stream offset of its first byte (bytes since reset). Default 0
    uint8_t length = 0;              ///< number of bytes it covers. Default 0
};

/// Counters of a `JigReplyDecoder`. Invariant: bytes = Σ event lengths + pendingBytes().
struct JigReplyCounters {
    uint32_t bytes = 0;              ///< bytes pushed. Default 0
    uint32_t starts = 0;             ///< 'S' replies. Default 0
    uint32_t nexts = 0;              ///< 'N' replies. Default 0
    uint32_t ends = 0;               ///< 'E' replies. Default 0
    uint32_t texts = 0;              ///< ASCII text replies (any of the four). Default 0
    uint32_t unrecognised = 0;       ///< Unrecognised events. Default 0
    uint32_t unrecognisedBytes = 0;  ///< bytes in Unrecognised events. Default 0
};

/// @brief Incremental decoder of the jig's replies, fed byte by byte; never buffers more than one text.
///
/// 'S', 'N', 'E' are single-byte events. A text is recognised when all its bytes have arrived (it may be split over
/// any number of pushes). Bytes that start a text but then differ from it, and bytes that start nothing, become one
/// Unrecognised event; the differing byte is then decoded afresh (so "He" + 'N' gives Unrecognised(2) and Next).
class JigReplyDecoder {
public:
    /// Maximum number of events one `push()` can produce.
    static constexpr uint8_t kMaxEventsPerByte = 2;

    JigReplyDecoder();

    /// @brief Forgets everything, including the stream offset and the counters.
    void reset();
    /// @brief Decodes one byte.
    /// @param byte next byte from the jig
    /// @param events destination of at least kMaxEventsPerByte events
    /// @return number of events written (0..2), in stream order
    uint8_t push(uint8_t byte, JigReplyEvent* events);
    /// @brief Ends a partial text (e.g. at a timeout or at the end of a recording): reports it as Unrecognised.
    /// @param events destination of at least one event
    /// @return number of events written (0 or 1)
    uint8_t flush(JigReplyEvent* events);
    /// @brief Bytes of a text that has started but is not complete yet.
    uint8_t pendingBytes() const { return m_matched; }
    /// @brief The counters.
    const JigReplyCounters& counters() const { return m_counters; }

private:
    uint8_t decodeFresh(uint8_t byte, uint32_t offset, JigReplyEvent* events);
    void count(const JigReplyEvent& e);

    JigReplyCounters m_counters;
    uint32_t m_textOffset;  // stream offset of the first byte of the pending text
    uint8_t m_matched;      // bytes of the pending text matched so far (0: none pending)
    uint8_t m_candidates;   // bit i: text i still matches
};

// ---------------------------------------------------------------------------------------------------------------
// Device side: the firmware's command parser
// ---------------------------------------------------------------------------------------------------------------

/// What a byte did to the device parser.
enum class JigDeviceEvent : uint8_t {
    None = 0,              ///< consumed, nothing to do
    SequenceLoaded,        ///< end marker parsed, 1..249 commands available: enable the drivers, wait for "St"
    SequenceRejected,      ///< end marker parsed, but 0 or more than 249 commands: nothing is loaded
    StartAccepted,         ///< "St" with a loaded sequence: reply 'S' and start command 0; the parser is now running
    StartWithoutSequence,  ///< "St" without a loaded sequence
    HeaderError,           ///< a wrong header byte
    Discarded,             ///< the byte arrived while running and was ignored (the old firmware does the same)
};

/// Result of one `JigDeviceParser::push()`.
struct JigDeviceResult {
    JigDeviceEvent event = JigDeviceEvent::None;  ///< what happened. Default None
    JigReply reply = JigReply::None;  ///< what to send back now (bytes from `jigReplyBytes()`). Default None
};

/// Where the device parser is in a message.
enum class JigParserStage : uint8_t {
    WaitHeader = 0,  ///< waiting for 'S'
    WaitSecond,      ///< got 'S', waiting for 'c' or 't'
    Receiving,       ///< after "Sc": command bytes until the end marker
};

/// @brief The firmware side of §1.2–§1.3: `treatSerialIncome()` as an incremental parser over one fixed buffer.
///
/// Feed every received byte to `push()` and send the returned reply. After SequenceLoaded, the commands are
/// `command(0)` … `command(commandCount() − 1)` (the end marker is not included). After StartAccepted the parser
/// discards bytes until the executor calls `endRun()` (at its 'E'), which also unloads the sequence: another
/// "Sc" … is needed for the next run, as with the old firmware ("St" again answers "Comandos nao enviados").
///
/// Byte-level behaviour, as the old firmware:
/// - waiting for 'S': any other byte answers "Header errado" and keeps waiting;
/// - after 'S': 'c' starts receiving (and unloads a loaded sequence), 't' starts or answers "Comandos nao
///   enviados", anything else answers "Header errado" and returns to waiting for 'S';
/// - receiving: every byte is a command byte; a 0x80 at position 8k+1 starts the end marker, which ends 6 bytes
///   later whatever they are. `endMarkerCanonical()` tells whether the 8 marker bytes were exactly
///   `00 80 00 00 00 80 00 00`.
///
/// Memory on the ATmega2560 (avr-gcc 5.4, measured with avr-size on a linked probe): the parser is 2005 bytes of
/// SRAM (249·8 = 1992 bytes of command buffer + 13 bytes of state), and the reply texts and tables add 108 bytes of
/// .data (AVR keeps constants in SRAM unless PROGMEM, which the core does not use): 2.1 KiB, 26 % of the 8 KiB,
/// about what the old firmware's 2000-byte buffer took. The end marker is not stored.
class JigDeviceParser {
public:
    JigDeviceParser();

    /// @brief Power-up state: waiting for 'S', nothing loaded, not running.
    void reset();
    /// @brief Parses one received byte.
    /// @param byte received byte
    /// @return event and the reply to send
    JigDeviceResult push(uint8_t byte);
    /// @brief The executor finished the run (sent 'E') or aborted it: accept bytes again; the sequence is unloaded.
    void endRun();

    /// @brief True from StartAccepted until `endRun()`.
    bool running() const { return m_running; }
    /// @brief True when a sequence is loaded and not yet started.
    bool sequenceLoaded() const { return m_loaded; }
    /// @brief True while a sequence is loaded or running (the commands are valid).
    bool hasCommands() const { return m_loaded || m_running; }
    /// @brief Number of commands of the loaded (or running) sequence; 0 when there is none.
    uint16_t commandCount() const { return hasCommands() ? m_count : uint16_t(0); }
    /// @brief Command `index` of the loaded or running sequence.
    /// @param index 0 .. commandCount() − 1; anything else gives the end marker
    motion::JigCommand command(uint16_t index) const;
    /// @brief The raw command bytes (8·commandCount()).
    const uint8_t* commandBytes() const { return m_buffer; }
    /// @brief True when the last end marker parsed was exactly `00 80 00 00 00 80 00 00`.
    bool endMarkerCanonical() const { return m_markerCanonical; }
    /// @brief Where the parser is in a message.
    JigParserStage stage() const { return m_stage; }
    /// @brief Number of commands of the last rejected sequence (saturates at 65535; 0 for an empty one).
    uint16_t rejectedCount() const { return m_rejectedCount; }

private:
    JigDeviceResult receive(uint8_t byte);

    uint8_t m_buffer[uint16_t(motion::kMaxCommands) * motion::kCommandBytes];
    uint16_t m_commands;       // complete commands received after "Sc" (saturates at 65535)
    uint16_t m_count;          // commands of the loaded sequence
    uint16_t m_rejectedCount;  // commands of the last rejected sequence
    JigParserStage m_stage;
    uint8_t m_phase;       // position of the next byte within its 8-byte command
    uint8_t m_markerSeen;  // bytes of the end marker seen so far (0: not in a marker)
    uint8_t m_previous;    // the byte before the current one (the marker's first byte)
    bool m_markerCanonical;
    bool m_loaded;
    bool m_running;
};

}  // namespace protocol
}  // namespace core
}  // namespace rimu
