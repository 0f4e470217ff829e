int shared;

int twice_plus(int n)
{
    return shared + 2 * n;
}
