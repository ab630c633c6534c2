// Arbitrary baud rates through termios2 / BOTHER. Kept in its own file because <asm/termbits.h>
// cannot be included together with <termios.h>.
#include <asm/ioctls.h>
#include <asm/termbits.h>
#include <sys/ioctl.h>

namespace vsa::hw::detail {

bool set_baud_termios2(int fd, unsigned baud) {
  struct termios2 tio {};
  if (::ioctl(fd, TCGETS2, &tio) != 0) return false;
  tio.c_cflag &= ~static_cast<tcflag_t>(CBAUD);
  tio.c_cflag |= BOTHER;
  tio.c_ispeed = baud;
  tio.c_ospeed = baud;
  return ::ioctl(fd, TCSETS2, &tio) == 0;
}

}  // namespace vsa::hw::detail
