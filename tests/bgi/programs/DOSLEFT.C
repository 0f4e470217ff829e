/* DOS leftovers all in one: CRLF line ends, a ^Z at the end, upper-case and DOS-path
   #include names, a no-break space and Latin-1 in a comment (café), CP437 box characters
   in a string, implicit-int main, a K&R function definition, conio text before graphics,
   itoa for the labels and a far pointer. */
#include <GRAPHICS.H>
#include "C:\TC\INCLUDE\CONIO.H"
#include <Stdlib.h>
#include <DOS.H>
#include <alloc.h>

int far *heights;

int square(n)
int n;
{
    return n * n;
}

main()
{
    int gd = DETECT, gm, i;
    char label[8];

    clrscr();
    gotoxy(10, 2);
    textcolor(YELLOW);
    cprintf("ÉÍÍ DOS leftovers ÍÍ»");
    heights = (int far *)farmalloc(8 * sizeof(int));
    for (i = 0; i < 8; i++)
        heights[i] = square(i + 1) * 5;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (i = 0; i < 8; i++) {
        setfillstyle(SOLID_FILL, i % 7 + 9);
        bar(40 + i * 70, 440 - heights[i], 90 + i * 70, 440);
        itoa(heights[i], label, 10);
        outtextxy(45 + i * 70, 425 - heights[i], label);
        itoa(heights[i], label, 16);
        outtextxy(45 + i * 70, 450, label);
    }
    outtextxy(10, 10, "bars of n*n*5: decimal above, hex below");
    farfree(heights);
    getch();
    closegraph();
    return 0;
}
