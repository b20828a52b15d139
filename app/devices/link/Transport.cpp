// SPDX-License-Identifier: Apache-2.0
#include "devices/link/Transport.hpp"

namespace rimu::devices {

Transport::Transport(QObject* parent) : QObject(parent) {}

Transport::~Transport() = default;

void Transport::setState(State state, const QString& error) {
    m_error = state == State::Failed ? error : QString();
    if (state == m_state) {
        return;
    }
    m_state = state;
    emit stateChanged(state);
}

}  // namespace rimu::devices
