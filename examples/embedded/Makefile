# Embedded example: host check of the control loop and a Cortex-M4F build with a code size and
# stack usage report. Uses only generated/2r_mixed/arm2r.{c,h} (committed).
GEN := ../../generated/2r_mixed
BUILD := build
STRICT := -std=c99 -Wall -Wextra -pedantic -Werror
CC ?= cc
ARM_CC ?= arm-none-eabi-gcc
M4F := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
TARGET_DEFS := -DMIXEDCTL_SINGLE=1 -Dcasadi_int=int -DMIXEDCTL_TICK_S=1e-3f

.PHONY: all host target config clean

all: host target

$(BUILD):
	mkdir -p $(BUILD)

host: | $(BUILD)
	$(CC) $(STRICT) -D_DEFAULT_SOURCE -O2 -I$(GEN) -I. host_main.c control_loop.c $(GEN)/arm2r.c -lm -o $(BUILD)/host_loop
	./$(BUILD)/host_loop
	$(CC) $(STRICT) -D_DEFAULT_SOURCE -O2 -I$(GEN) -I. host_sensed.c sensed_loop.c $(GEN)/arm2r.c -lm -o $(BUILD)/host_sensed
	./$(BUILD)/host_sensed

# sensed_config.h from the project (the Kalman gain and the controller's gains): after a
# change of the 2R, its scenario or the estimator
config:
	cd ../.. && .venv/bin/python examples/embedded/sensed_config.py

target: | $(BUILD)
	$(ARM_CC) $(STRICT) -Os $(M4F) $(TARGET_DEFS) -fstack-usage -ffunction-sections -fdata-sections -I$(GEN) -I. -c $(GEN)/arm2r.c -o $(BUILD)/arm2r.o
	$(ARM_CC) $(STRICT) -Os $(M4F) $(TARGET_DEFS) -fstack-usage -ffunction-sections -fdata-sections -I$(GEN) -I. -c control_loop.c -o $(BUILD)/control_loop.o
	$(ARM_CC) $(STRICT) -Os $(M4F) $(TARGET_DEFS) -fstack-usage -I$(GEN) -I. -c target_main.c -o $(BUILD)/target_main.o
	$(ARM_CC) $(M4F) -specs=nosys.specs -Wl,--gc-sections $(BUILD)/target_main.o $(BUILD)/control_loop.o $(BUILD)/arm2r.o -lm -o $(BUILD)/arm2r_m4f.elf
	$(ARM_CC) $(STRICT) -Os $(M4F) $(TARGET_DEFS) -fstack-usage -ffunction-sections -fdata-sections -I$(GEN) -I. -c sensed_loop.c -o $(BUILD)/sensed_loop.o
	$(ARM_CC) $(STRICT) -Os $(M4F) $(TARGET_DEFS) -fstack-usage -I$(GEN) -I. -c target_sensed.c -o $(BUILD)/target_sensed.o
	$(ARM_CC) $(M4F) -specs=nosys.specs -Wl,--gc-sections $(BUILD)/target_sensed.o $(BUILD)/sensed_loop.o $(BUILD)/arm2r.o -lm -o $(BUILD)/arm2r_sensed_m4f.elf
	python3 report.py $(BUILD)

clean:
	rm -rf $(BUILD)
