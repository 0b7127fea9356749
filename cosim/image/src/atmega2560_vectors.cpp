#include "cosim/atmega2560_vectors.h"

#include <array>

namespace cosim {

namespace {

// Index = avr-gcc vector number; order and names from Table 14-1.
constexpr std::array<std::string_view, kAtmega2560VectorCount> kNames = {
    "RESET",        "INT0",         "INT1",         "INT2",         "INT3",         "INT4",         "INT5",
    "INT6",         "INT7",         "PCINT0",       "PCINT1",       "PCINT2",       "WDT",          "TIMER2_COMPA",
    "TIMER2_COMPB", "TIMER2_OVF",   "TIMER1_CAPT",  "TIMER1_COMPA", "TIMER1_COMPB", "TIMER1_COMPC", "TIMER1_OVF",
    "TIMER0_COMPA", "TIMER0_COMPB", "TIMER0_OVF",   "SPI_STC",      "USART0_RX",    "USART0_UDRE",  "USART0_TX",
    "ANALOG_COMP",  "ADC",          "EE_READY",     "TIMER3_CAPT",  "TIMER3_COMPA", "TIMER3_COMPB", "TIMER3_COMPC",
    "TIMER3_OVF",   "USART1_RX",    "USART1_UDRE",  "USART1_TX",    "TWI",          "SPM_READY",    "TIMER4_CAPT",
    "TIMER4_COMPA", "TIMER4_COMPB", "TIMER4_COMPC", "TIMER4_OVF",   "TIMER5_CAPT",  "TIMER5_COMPA", "TIMER5_COMPB",
    "TIMER5_COMPC", "TIMER5_OVF",   "USART2_RX",    "USART2_UDRE",  "USART2_TX",    "USART3_RX",    "USART3_UDRE",
    "USART3_TX",
};

}  // namespace

std::string_view Atmega2560VectorName(int avr_gcc_vector) {
  if (avr_gcc_vector < 0 || avr_gcc_vector >= kAtmega2560VectorCount) return {};
  return kNames[static_cast<std::size_t>(avr_gcc_vector)];
}

std::string Atmega2560VectorNameOrNumber(int avr_gcc_vector) {
  const std::string_view name = Atmega2560VectorName(avr_gcc_vector);
  return name.empty() ? "vector " + std::to_string(avr_gcc_vector) : std::string(name);
}

std::string AvrGccVectorSymbol(int avr_gcc_vector) { return "__vector_" + std::to_string(avr_gcc_vector); }

}  // namespace cosim
