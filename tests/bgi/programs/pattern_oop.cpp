// The lab's pattern with a DDA line and a Bresenham circle, in C++ with inheritance and
// function overloading: an outer circle, the equilateral triangle inscribed in it and the
// triangle's incircle. Turbo C++ style: iostream.h, classes, void main.
#include <iostream.h>
#include <graphics.h>
#include <conio.h>
#include <math.h>

class Shape {
protected:
    int color;

public:
    Shape(int c) : color(c) {}
    void dot(int x, int y) { putpixel(x, y, color); }
};

class DDALine : public Shape {
public:
    DDALine(int c) : Shape(c) {}
    void draw(int x1, int y1, int x2, int y2)
    {
        int steps = abs(x2 - x1) > abs(y2 - y1) ? abs(x2 - x1) : abs(y2 - y1);
        float x = x1, y = y1;
        float dx = (x2 - x1) / (float)steps, dy = (y2 - y1) / (float)steps;
        for (int i = 0; i <= steps; i++) {
            dot((int)floor(x + 0.5), (int)floor(y + 0.5));
            x += dx;
            y += dy;
        }
    }
    // overloaded: a closed polygon through n points
    void draw(int n, int *px, int *py)
    {
        for (int i = 0; i < n; i++)
            draw(px[i], py[i], px[(i + 1) % n], py[(i + 1) % n]);
    }
};

class BresenhamCircle : public Shape {
public:
    BresenhamCircle(int c) : Shape(c) {}
    void draw(int xc, int yc, int r)
    {
        int x = 0, y = r, d = 3 - 2 * r;
        while (x <= y) {
            dot(xc + x, yc + y); dot(xc - x, yc + y); dot(xc + x, yc - y); dot(xc - x, yc - y);
            dot(xc + y, yc + x); dot(xc - y, yc + x); dot(xc + y, yc - x); dot(xc - y, yc - x);
            if (d < 0)
                d += 4 * x + 6;
            else {
                d += 4 * (x - y) + 10;
                y--;
            }
            x++;
        }
    }
};

void main()
{
    int gd = DETECT, gm;
    int xc = 320, yc = 250, r = 200;
    int px[3], py[3];

    initgraph(&gd, &gm, "C:\\TC\\BGI");
    BresenhamCircle outer(LIGHTCYAN), inner(YELLOW);
    DDALine triangle(LIGHTGREEN);
    for (int k = 0; k < 3; k++) {
        double a = M_PI / 2 + k * 2 * M_PI / 3;
        px[k] = xc + (int)floor(r * cos(a) + 0.5);
        py[k] = yc - (int)floor(r * sin(a) + 0.5);
    }
    outer.draw(xc, yc, r);
    triangle.draw(3, px, py);
    inner.draw(xc, yc, r / 2);
    cout << "pattern drawn" << endl;
    getch();
    closegraph();
}
