/* Two files make one program; the other file's function is declared implicitly (old C). */
#include <stdio.h>

int shared; /* a tentative definition in both files, as old linkers merged them */

int main(int argc, char **argv)
{
    shared = 40;
    printf("%d %s\n", twice_plus(argc), argc > 1 ? argv[1] : "-");
    return argc == 3 ? 7 : 0;
}
