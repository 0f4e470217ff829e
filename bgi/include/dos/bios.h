/* bios.h for old DOS programs: bioskey on the graphics window's key queue. */
#ifndef DFBGI_DOS_BIOS_H
#define DFBGI_DOS_BIOS_H

#ifdef __cplusplus
extern "C" {
#endif

/* command 0: wait for a key, return scan code << 8 | ASCII (0 for extended keys);
   command 1: non-zero when a key is waiting (the key stays queued; the value is 1, not the key);
   command 2: the shift flags (always 0).
   _bios_keybrd takes the same commands (_KEYBRD_READ, _KEYBRD_READY, _KEYBRD_SHIFTSTATUS). */
int bioskey(int command);
unsigned _bios_keybrd(unsigned command);
#define _KEYBRD_READ 0
#define _KEYBRD_READY 1
#define _KEYBRD_SHIFTSTATUS 2

#ifdef __cplusplus
}
#endif

#endif
