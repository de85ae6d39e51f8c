// Uses the installed steady::control: its umbrella header compiles against the install and a
// function of the library links (steady::otg comes along as its dependency).
#include <cstdio>
#include <steady/control/control.hpp>

int main() {
  std::printf("consumer: steady::control links (event kind \"%s\")\n",
              steady::control::to_string(steady::control::EventKind::Takeover));
  return 0;
}
