# Prints avr-size of the firmware and fails when it does not fit the ATmega2560.
# Flash: 256 KB less the 8 KB the Mega's serial bootloader keeps; RAM: 8 KB SRAM, of which
# .data and .bss are static, the rest is stack.
set(FLASH_LIMIT 253952)
set(RAM_LIMIT 8192)
execute_process(COMMAND ${AVR_SIZE} --format=berkeley ${ELF}
  OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "avr-size failed on ${ELF}")
endif()
string(REGEX MATCH "\n[ \t]*([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" m "${out}")
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
math(EXPR flash_pct "${flash} * 100 / ${FLASH_LIMIT}")
math(EXPR ram_pct "${ram} * 100 / ${RAM_LIMIT}")
message(STATUS "hribench-firmware: flash ${flash} of ${FLASH_LIMIT} bytes (${flash_pct}%), "
               "static RAM ${ram} of ${RAM_LIMIT} bytes (${ram_pct}%)")
if(flash GREATER FLASH_LIMIT)
  message(FATAL_ERROR "firmware needs ${flash} bytes of flash; the ATmega2560 has ${FLASH_LIMIT}")
endif()
if(ram GREATER RAM_LIMIT)
  message(FATAL_ERROR "firmware needs ${ram} bytes of RAM; the ATmega2560 has ${RAM_LIMIT}")
endif()
