# SPDX-License-Identifier: Apache-2.0
# Wire protocol tests (jig legacy, RIMU legacy, framed).
