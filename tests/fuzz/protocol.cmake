# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets of the wire-protocol decoders (core/protocol).
