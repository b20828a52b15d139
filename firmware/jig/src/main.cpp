// SPDX-License-Identifier: Apache-2.0
/// @file main.cpp
/// The jig firmware's main loop: core's device-side parser (`JigDeviceParser`) takes the host's bytes, core's
/// scheduler (through `StepProducer`) turns a loaded sequence into timer compares, and the replies of the 2018
/// firmware go back: 'S' at "St", 'N' at each further command start, 'E' at the end, the ASCII error texts, and the
/// additions "Comandos demais" / "Lista vazia" (from core) and "Base no limite\r\n" (base travel limit reached; once
/// per command, when the first suppressed step is due). Old scripts print an unrecognised-byte warning for the
/// additions and go on.

#include "Board.hpp"
#include "Serial.hpp"
#include "StepPlayer.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"

#include <avr/interrupt.h>
#include <stdint.h>

namespace {

namespace cm = rimu::core::motion;
namespace cp = rimu::core::protocol;
namespace fj = rimu::firmware::jig;

// The added report. It starts with a letter no other reply starts with and contains no byte that starts a reply, so
// a decoder that resynchronises on 'S', 'N', 'E' and the text initials stays in step.
const uint8_t kReplyNext = cp::kJigReplyNext;
const uint8_t kReplyEnd = cp::kJigReplyEnd;
// Events produced per main-loop pass, so that replies and received bytes are handled between batches.
constexpr uint8_t kProduceBatch = 8U;
// The main loop sleeps until this many slots of the next event's queue are free (a quarter of a motor queue).
constexpr uint8_t kRefillRoom = fj::kMotorQueueSize / 4U;

enum class AppState : uint8_t { Idle, Loaded, Running };

cp::JigDeviceParser g_parser;
fj::StepProducer g_producer;
AppState g_state = AppState::Idle;
int32_t g_basePosition = 0;  // µsteps from power-up, kept across runs (the 2018 counter is cleared only by reset)
uint8_t g_nextsSent = 0;
uint8_t g_limitsSent = 0;

void sendReply(cp::JigReply reply) {
    uint8_t length = 0;
    const uint8_t* bytes = cp::jigReplyBytes(reply, length);
    if (bytes != nullptr) {
        fj::serial::write(bytes, length);
    }
}

// The scheduler reads the commands from the parser's buffer (valid from SequenceLoaded to `endRun()`, unless a
// new "Sc" starts overwriting it: then the producer stops, see `producerReady()`).
cm::JigCommand parserCommand(const void* context, uint16_t index) {
    return static_cast<const cp::JigDeviceParser*>(context)->command(index);
}

bool producerReady() { return g_state != AppState::Idle && g_parser.hasCommands() && !g_producer.done(); }

// Produces up to `budget` events (255: until a queue is full), then tells the ISRs how far the player is.
void produce(uint8_t budget) {
    if (!producerReady()) {
        return;
    }
    fj::board::RunQueues& q = fj::board::queues();
    bool any = false;
    while (budget > 0U && g_producer.produce(q.base, q.top, q.ticks, q.commands)) {
        any = true;
        if (budget != 255U) {
            --budget;
        }
    }
    if (any) {
        fj::board::publishHorizon(g_producer.horizon());
    }
    if (g_producer.done()) {
        fj::board::publishDone();
    }
}

void prefill() { produce(255U); }

void loadSequence() {
    cm::JigCommandSource source;
    source.get = &parserCommand;
    source.context = &g_parser;
    fj::board::resetRun();
    g_producer.load(source, g_parser.commandCount(), g_basePosition);
    prefill();
    fj::board::setDrivers(true);  // as in 2018: holding torque from the parsed sequence on
    g_state = AppState::Loaded;
}

void startSequence() {
    sendReply(cp::JigReply::Start);
    prefill();
    g_nextsSent = 0;
    g_limitsSent = 0;
    fj::board::setMovingLed(true);
    fj::board::startRun(g_basePosition);
    g_state = AppState::Running;
}

void handleByte(uint8_t byte) {
    const cp::JigDeviceResult r = g_parser.push(byte);
    switch (r.event) {
        case cp::JigDeviceEvent::SequenceLoaded:
            loadSequence();
            break;
        case cp::JigDeviceEvent::SequenceRejected:
            fj::board::resetRun();
            fj::board::setDrivers(false);
            g_state = AppState::Idle;
            sendReply(r.reply);
            break;
        case cp::JigDeviceEvent::StartAccepted:
            startSequence();
            break;
        case cp::JigDeviceEvent::None:
        case cp::JigDeviceEvent::StartWithoutSequence:
        case cp::JigDeviceEvent::HeaderError:
        case cp::JigDeviceEvent::Discarded:
            sendReply(r.reply);
            break;
    }
}

// Replies whose time the ramp timer decided: 'N' for every command start after the first, the base-limit
// reports, then 'E'.
void sendRunReplies() {
    const uint8_t starts = fj::board::commandStarts();
    while (starts != 0U && uint8_t(starts - 1U) != g_nextsSent) {
        if (!fj::serial::tryWrite(&kReplyNext, 1U)) {
            return;
        }
        g_nextsSent = uint8_t(g_nextsSent + 1U);
    }
    while (fj::board::limitReports() != g_limitsSent) {
        uint8_t length = 0;
        const uint8_t* text = cp::jigReplyBytes(cp::JigReply::BaseLimit, length);
        if (!fj::serial::tryWrite(text, length)) {
            return;
        }
        g_limitsSent = uint8_t(g_limitsSent + 1U);
    }
    if (fj::board::runEnded()) {
        fj::serial::write(&kReplyEnd, 1U);
        g_basePosition = g_producer.basePosition();
        g_parser.endRun();
        fj::board::resetRun();
        fj::board::setDrivers(false);
        fj::board::setMovingLed(false);
        g_state = AppState::Idle;
    }
}

bool producerHasWork() {
    if (!producerReady()) {
        return false;
    }
    const fj::board::RunQueues& q = fj::board::queues();
    return !g_producer.blocked(q.base, q.top, q.ticks, q.commands, kRefillRoom);
}

// Called with interrupts off: is there anything to do before sleeping?
bool busy() {
    if (fj::serial::available() || producerHasWork()) {
        return true;
    }
    if (g_state != AppState::Running) {
        return false;
    }
    const uint8_t starts = fj::board::commandStarts();
    return (starts != 0U && uint8_t(starts - 1U) != g_nextsSent) || fj::board::limitReports() != g_limitsSent ||
           fj::board::runEnded();
}

}  // namespace

int main() {
    fj::board::init();
    fj::serial::init();
    sei();
    for (;;) {
        uint8_t byte = 0;
        while (fj::serial::read(byte)) {
            handleByte(byte);
        }
        if (g_state == AppState::Running) {
            sendRunReplies();  // before producing: a reply waits at most one batch
        }
        if (producerHasWork()) {
            if (g_state == AppState::Running) {
                fj::board::sampleLead();  // just before refilling is when the lead is smallest
            }
            produce(kProduceBatch);  // in batches: a wake-up for a single free slot would cost more than the event
        }
        fj::board::diagnostics().rxOverflows = fj::serial::rxOverflows();
        fj::board::sleepUnless(&busy);
    }
}
