#pragma once
// Interrupt vectors of the ATmega2560 (datasheet DS40002211A, Table 14-1
// "Reset and Interrupt Vectors"). The datasheet numbers them from 1 (RESET);
// avr-gcc and simavr number them from 0, so datasheet vector n is avr-gcc's
// __vector_{n-1}: INT4 is datasheet vector 6, __vector_5.
#include <string>
#include <string_view>

namespace cosim {

inline constexpr int kAtmega2560VectorCount = 57;  // 0 (RESET) .. 56 (USART3_TX)
// Bytes per vector table slot: each holds a 2-word JMP.
inline constexpr int kAtmega2560VectorSlotBytes = 4;

// "INT4" for 5; "" outside 0..56. Names as avr-libc spells them without
// the _vect suffix (the datasheet's "TIMER0 OVF" is "TIMER0_OVF").
std::string_view Atmega2560VectorName(int avr_gcc_vector);

// The name, or "vector 60" for a number outside the table.
std::string Atmega2560VectorNameOrNumber(int avr_gcc_vector);

// "__vector_5".
std::string AvrGccVectorSymbol(int avr_gcc_vector);

}  // namespace cosim
