#if !!(SB_A && (SB_B || (1)))
#endif
#include "/etc/passwd"
#ifdef X
