"""The generated C on microcontrollers: bare-metal builds run on QEMU's Cortex-M boards."""
