// A Turbo C++ program with DOS leftovers: upper-case names, a header in a sub-folder named
// with a backslash and another case, CRLF, ^Z, void main.
#include <IOSTREAM.H>
#include "shapes\point.h"
#include <CONIO.H>

void main()
{
    int i;
    for (i = 0; i < 3; i++)
        ;
    Point p(3, 4);
    cout << "point " << p.x << "," << p.y << " i=" << i << endl;
    cout << "area " << area(p) << endl;
}
