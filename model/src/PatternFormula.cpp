// PatternFormula: the formula language of docs/PATTERNS.md ("Formula patterns"): a tokenizer, a
// recursive-descent parser to a flat syntax tree, name resolution, and an evaluator in checked
// 64-bit integer arithmetic. Every error carries the character where it is.
#include "model/PatternFormula.h"

#include "model/Patterns.h"

#include <QSet>

#include <algorithm>
#include <limits>
#include <numeric>

namespace model {

QString FormulaError::toString() const {
    if (position < 0)
        return message;
    return QStringLiteral("line %1, column %2: %3").arg(line).arg(column).arg(message);
}

namespace {

using Int = long long;
constexpr Int kIntMax = std::numeric_limits<Int>::max();
constexpr Int kIntMin = std::numeric_limits<Int>::min();
/// Syntax trees deeper than this (long chains such as 1+1+…+1) are refused, which bounds the
/// evaluator's recursion.
constexpr int kMaxTreeDepth = 400;
/// Node evaluations allowed for one evaluate() call (hole counts up to the sector limit times a
/// formula of the longest length stay well below it).
constexpr Int kEvaluationBudget = 200'000'000;

FormulaError errorAt(const QString& text, int position, const QString& message) {
    FormulaError e;
    e.message = message;
    if (position < 0)
        return e;
    e.position = position;
    e.line = 1;
    int lineStart = 0;
    for (int k = 0; k < position && k < text.size(); ++k) {
        if (text[k] == QLatin1Char('\n')) {
            ++e.line;
            lineStart = k + 1;
        }
    }
    e.column = position - lineStart + 1;
    return e;
}

// ---- tokens ---------------------------------------------------------------------------------

enum class Tok {
    End,
    Newline,
    Number,
    Ident,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Comma,
    Plus,
    Minus,
    Star,
    Slash,
    Less,
    LessEq,
    Greater,
    GreaterEq,
    EqEq,
    NotEq,
    Assign,
    Semicolon,
};

struct Token {
    Tok kind = Tok::End;
    int position = 0;
    Int number = 0;
    QString text;
};

QString describe(const Token& t) {
    switch (t.kind) {
    case Tok::End:
        return QStringLiteral("end of the formula");
    case Tok::Newline:
        return QStringLiteral("end of the line");
    case Tok::Number:
    case Tok::Ident:
        return QStringLiteral("'%1'").arg(t.text);
    default:
        return QStringLiteral("'%1'").arg(t.text);
    }
}

// ---- syntax tree ----------------------------------------------------------------------------

enum class Op {
    Number,
    Name, // an identifier before resolution
    Var,  // value: 0 i, 1 n, 2 m, 3 N
    Param,
    Neg,
    Not,
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    If,
    Floor, // a / b rounded down (b = -1: a itself)
    Ceil,  // a / b rounded up (b = -1: a itself)
    Min,
    Max,
    Abs,
    Gcd,
};

struct Node {
    Op op = Op::Number;
    int position = 0; // the operator or the token
    int start = 0;    // where the whole expression starts
    int depth = 1;
    Int value = 0;
    int a = -1, b = -1, c = -1;
    std::vector<int> args; // min, max
    QString name;          // Op::Name
};

struct StringStatement {
    int position = 0;
    int from = -1;
    int to = -1;
    int condition = -1;
};

struct Declaration {
    QString key;
    int position = 0;
    int defaultExpr = -1;
    int low = -1, high = -1;
    bool lowOpen = false, highOpen = false;
    QString rangeText;
};

const QStringList& reservedWords() {
    static const QStringList words = {"i",     "j",    "n",   "m",    "N",    "mod", "and",
                                      "or",    "not",  "if",  "then", "else", "in",  "proportional",
                                      "floor", "ceil", "min", "max",  "abs",  "gcd"};
    return words;
}

bool isFunctionName(const QString& s) {
    return s == QLatin1String("floor") || s == QLatin1String("ceil") || s == QLatin1String("min") ||
           s == QLatin1String("max") || s == QLatin1String("abs") || s == QLatin1String("gcd");
}

/// The parsed formula (PatternFormula::Impl is this; the parser and evaluator work on it).
struct FormulaData {
    QString text;
    bool valid = false;
    bool proportional = false;
    FormulaError parseError;
    std::vector<Node> nodes;
    std::vector<StringStatement> strings;
    std::vector<Declaration> declarations;
    QList<FormulaParameter> parameters;
};

using Impl = FormulaData;

// ---- evaluation -----------------------------------------------------------------------------

class Evaluator {
public:
    Evaluator(const Impl& formula, FormulaError* error) : f_(formula), error_(error) {}

    Int vars[4] = {0, 0, 0, 0}; // i, n, m, N
    std::vector<Int> params;
    QString context; // " (at i = 3)"
    Int budget = kEvaluationBudget;

    bool failed() const { return failed_; }

    bool fail(int position, const QString& message) {
        if (!failed_ && error_)
            *error_ = errorAt(f_.text, position, message + context);
        failed_ = true;
        return false;
    }

    bool eval(int id, Int* out) {
        const Node& node = f_.nodes[size_t(id)];
        if (--budget < 0)
            return fail(node.start, QStringLiteral("the formula takes too long to evaluate"));
        Int a = 0, b = 0;
        switch (node.op) {
        case Op::Number:
            *out = node.value;
            return true;
        case Op::Name:
            return fail(node.position, QStringLiteral("unresolved name"));
        case Op::Var:
            *out = vars[node.value];
            return true;
        case Op::Param:
            *out = params[size_t(node.value)];
            return true;
        case Op::Neg:
            if (!eval(node.a, &a))
                return false;
            if (a == kIntMin)
                return overflow(node);
            *out = -a;
            return true;
        case Op::Not:
            if (!eval(node.a, &a))
                return false;
            *out = a == 0;
            return true;
        case Op::And:
            if (!eval(node.a, &a))
                return false;
            if (a == 0) {
                *out = 0;
                return true;
            }
            if (!eval(node.b, &b))
                return false;
            *out = b != 0;
            return true;
        case Op::Or:
            if (!eval(node.a, &a))
                return false;
            if (a != 0) {
                *out = 1;
                return true;
            }
            if (!eval(node.b, &b))
                return false;
            *out = b != 0;
            return true;
        case Op::If:
            if (!eval(node.a, &a))
                return false;
            return eval(a != 0 ? node.b : node.c, out);
        case Op::Min:
        case Op::Max: {
            Int best = 0;
            for (size_t k = 0; k < node.args.size(); ++k) {
                Int v = 0;
                if (!eval(node.args[k], &v))
                    return false;
                if (k == 0 || (node.op == Op::Min ? v < best : v > best))
                    best = v;
            }
            *out = best;
            return true;
        }
        case Op::Abs:
            if (!eval(node.a, &a))
                return false;
            if (a == kIntMin)
                return overflow(node);
            *out = a < 0 ? -a : a;
            return true;
        case Op::Floor:
        case Op::Ceil:
            if (!eval(node.a, &a))
                return false;
            if (node.b < 0) {
                *out = a;
                return true;
            }
            if (!eval(node.b, &b))
                return false;
            return divide(node, a, b, node.op == Op::Ceil, out);
        default:
            break;
        }
        if (!eval(node.a, &a) || !eval(node.b, &b))
            return false;
        switch (node.op) {
        case Op::Add:
            return !__builtin_add_overflow(a, b, out) || overflow(node);
        case Op::Sub:
            return !__builtin_sub_overflow(a, b, out) || overflow(node);
        case Op::Mul:
            return !__builtin_mul_overflow(a, b, out) || overflow(node);
        case Op::Div:
            return divide(node, a, b, false, out);
        case Op::Mod:
            if (b == 0)
                return fail(node.position, QStringLiteral("mod by zero"));
            if (b == -1) {
                *out = 0;
                return true;
            }
            *out = a % b;
            if (*out != 0 && ((*out < 0) != (b < 0)))
                *out += b;
            return true;
        case Op::Lt:
            *out = a < b;
            return true;
        case Op::Le:
            *out = a <= b;
            return true;
        case Op::Gt:
            *out = a > b;
            return true;
        case Op::Ge:
            *out = a >= b;
            return true;
        case Op::Eq:
            *out = a == b;
            return true;
        case Op::Ne:
            *out = a != b;
            return true;
        case Op::Gcd: {
            const auto magnitude = [](Int v) {
                return v < 0 ? 0ULL - static_cast<unsigned long long>(v)
                             : static_cast<unsigned long long>(v);
            };
            const unsigned long long g = std::gcd(magnitude(a), magnitude(b));
            if (g > static_cast<unsigned long long>(kIntMax))
                return overflow(node);
            *out = Int(g);
            return true;
        }
        default:
            return fail(node.position, QStringLiteral("internal error: unknown operation"));
        }
    }

private:
    bool overflow(const Node& node) {
        return fail(node.position, QStringLiteral("integer overflow"));
    }

    bool divide(const Node& node, Int a, Int b, bool up, Int* out) {
        if (b == 0)
            return fail(node.position, QStringLiteral("division by zero"));
        if (a == kIntMin && b == -1)
            return overflow(node);
        Int q = a / b;
        const Int r = a % b;
        if (r != 0) {
            const bool negative = (r < 0) != (b < 0); // the exact quotient is negative
            if (!up && negative)
                --q;
            else if (up && !negative)
                ++q;
        }
        *out = q;
        return true;
    }

    const Impl& f_;
    FormulaError* error_;
    bool failed_ = false;
};

// ---- parser ---------------------------------------------------------------------------------

class Parser {
public:
    explicit Parser(Impl& impl) : f_(impl), text_(impl.text) {}

    bool run() {
        if (text_.size() > kMaxFormulaLength)
            return fail(
                kMaxFormulaLength,
                QStringLiteral("the formula is longer than %1 characters").arg(kMaxFormulaLength));
        if (!tokenize())
            return false;
        while (true) {
            while (peek().kind == Tok::Newline || peek().kind == Tok::Semicolon)
                ++at_;
            if (peek().kind == Tok::End)
                break;
            if (!statement())
                return false;
            const Token& t = peek();
            if (t.kind == Tok::Assign)
                return fail(t.position, QStringLiteral("unexpected '=' (compare with ==)"));
            if (t.kind != Tok::Newline && t.kind != Tok::Semicolon && t.kind != Tok::End)
                return fail(t.position,
                            QStringLiteral("unexpected %1 (one statement per line, or separate "
                                           "them with ';')")
                                .arg(describe(t)));
        }
        if (f_.strings.empty())
            return fail(int(text_.size()),
                        QStringLiteral("the formula has no strings: write j = … or (from, to)"));
        return resolve() && checkDeclarations();
    }

    bool fail(int position, const QString& message) {
        if (!failed_)
            f_.parseError = errorAt(text_, position, message);
        failed_ = true;
        return false;
    }

private:
    // -- tokens
    bool tokenize() {
        const int size = int(text_.size());
        int k = 0;
        int brackets = 0;
        auto push = [&](Tok kind, int position, int length) {
            tokens_.push_back({kind, position, 0, text_.mid(position, length)});
        };
        while (k < size) {
            const QChar c = text_[k];
            if (c == QLatin1Char(' ') || c == QLatin1Char('\t') || c == QLatin1Char('\r')) {
                ++k;
            } else if (c == QLatin1Char('\n')) {
                if (brackets == 0) // inside ( ) or [ ] a line may go on
                    push(Tok::Newline, k, 1);
                ++k;
            } else if (c == QLatin1Char('#')) {
                while (k < size && text_[k] != QLatin1Char('\n'))
                    ++k;
            } else if (c >= QLatin1Char('0') && c <= QLatin1Char('9')) {
                const int start = k;
                Int value = 0;
                while (k < size && text_[k] >= QLatin1Char('0') && text_[k] <= QLatin1Char('9')) {
                    if (__builtin_mul_overflow(value, Int(10), &value) ||
                        __builtin_add_overflow(value, Int(text_[k].unicode() - '0'), &value))
                        return fail(start, QStringLiteral("number too large"));
                    ++k;
                }
                if (k < size && (text_[k].isLetter() || text_[k] == QLatin1Char('_') ||
                                 text_[k] == QLatin1Char('.')))
                    return fail(k, text_[k] == QLatin1Char('.')
                                       ? QStringLiteral("only whole numbers are allowed")
                                       : QStringLiteral("expected an operator after a number "
                                                        "(write 2*i, not 2i)"));
                tokens_.push_back({Tok::Number, start, value, text_.mid(start, k - start)});
            } else if ((c >= QLatin1Char('a') && c <= QLatin1Char('z')) ||
                       (c >= QLatin1Char('A') && c <= QLatin1Char('Z')) || c == QLatin1Char('_')) {
                const int start = k;
                while (k < size &&
                       ((text_[k] >= QLatin1Char('a') && text_[k] <= QLatin1Char('z')) ||
                        (text_[k] >= QLatin1Char('A') && text_[k] <= QLatin1Char('Z')) ||
                        (text_[k] >= QLatin1Char('0') && text_[k] <= QLatin1Char('9')) ||
                        text_[k] == QLatin1Char('_')))
                    ++k;
                push(Tok::Ident, start, k - start);
            } else {
                const QChar next = k + 1 < size ? text_[k + 1] : QChar();
                Tok kind = Tok::End;
                int length = 1;
                switch (c.unicode()) {
                case '(':
                    kind = Tok::LParen;
                    break;
                case ')':
                    kind = Tok::RParen;
                    break;
                case '[':
                    kind = Tok::LBracket;
                    break;
                case ']':
                    kind = Tok::RBracket;
                    break;
                case ',':
                    kind = Tok::Comma;
                    break;
                case '+':
                    kind = Tok::Plus;
                    break;
                case '-':
                    kind = Tok::Minus;
                    break;
                case '*':
                    kind = Tok::Star;
                    break;
                case '/':
                    kind = Tok::Slash;
                    break;
                case ';':
                    kind = Tok::Semicolon;
                    break;
                case '<':
                    kind = next == QLatin1Char('=') ? Tok::LessEq : Tok::Less;
                    break;
                case '>':
                    kind = next == QLatin1Char('=') ? Tok::GreaterEq : Tok::Greater;
                    break;
                case '=':
                    kind = next == QLatin1Char('=') ? Tok::EqEq : Tok::Assign;
                    break;
                case '!':
                    if (next != QLatin1Char('='))
                        return fail(k, QStringLiteral("unexpected '!' (write != or not)"));
                    kind = Tok::NotEq;
                    break;
                case '%':
                    return fail(k, QStringLiteral("unexpected '%' (write mod)"));
                default:
                    return fail(k, QStringLiteral("unexpected character '%1'").arg(c));
                }
                if (kind == Tok::LParen || kind == Tok::LBracket)
                    ++brackets;
                else if ((kind == Tok::RParen || kind == Tok::RBracket) && brackets > 0)
                    --brackets;
                if (kind == Tok::LessEq || kind == Tok::GreaterEq || kind == Tok::EqEq ||
                    kind == Tok::NotEq)
                    length = 2;
                push(kind, k, length);
                k += length;
            }
        }
        tokens_.push_back({Tok::End, size, 0, QString()});
        return true;
    }

    const Token& peek(int ahead = 0) const {
        const size_t k = std::min(at_ + size_t(ahead), tokens_.size() - 1);
        return tokens_[k];
    }
    const Token& take() {
        const Token& t = tokens_[at_];
        if (at_ + 1 < tokens_.size())
            ++at_;
        return t;
    }
    bool isWord(const Token& t, const char* word) const {
        return t.kind == Tok::Ident && t.text == QLatin1String(word);
    }
    bool expect(Tok kind, const char* what) {
        if (peek().kind != kind)
            return fail(peek().position, QStringLiteral("expected %1").arg(QLatin1String(what)));
        take();
        return true;
    }
    bool expectWord(const char* word) {
        if (!isWord(peek(), word))
            return fail(peek().position, QStringLiteral("expected '%1'").arg(QLatin1String(word)));
        take();
        return true;
    }

    // -- nodes
    int add(Node node) {
        int depth = 0;
        for (int child : {node.a, node.b, node.c})
            if (child >= 0)
                depth = std::max(depth, f_.nodes[size_t(child)].depth);
        for (int child : node.args)
            depth = std::max(depth, f_.nodes[size_t(child)].depth);
        node.depth = depth + 1;
        if (node.depth > kMaxTreeDepth) {
            fail(node.position, QStringLiteral("the expression is too long (more than %1 levels "
                                               "deep)")
                                    .arg(kMaxTreeDepth));
            return -1;
        }
        f_.nodes.push_back(std::move(node));
        return int(f_.nodes.size()) - 1;
    }
    int binary(Op op, int position, int left, int right) {
        Node n;
        n.op = op;
        n.position = position;
        n.start = f_.nodes[size_t(left)].start;
        n.a = left;
        n.b = right;
        return add(std::move(n));
    }

    struct Nest {
        Parser& p;
        bool ok;
        Nest(Parser& parser, int position) : p(parser) {
            ok = ++p.depth_ <= kMaxFormulaNesting;
            if (!ok)
                p.fail(position, QStringLiteral("nested too deeply (more than %1 levels)")
                                     .arg(kMaxFormulaNesting));
        }
        ~Nest() { --p.depth_; }
    };

    // -- statements
    bool statement() {
        const Token& first = peek();
        const Tok after = peek(1).kind;
        const bool lineEnds = after == Tok::Newline || after == Tok::Semicolon || after == Tok::End;
        if (isWord(first, "proportional") && lineEnds) {
            if (f_.proportional)
                return fail(first.position, QStringLiteral("'proportional' is given twice"));
            f_.proportional = true;
            take();
            return true;
        }
        if (isWord(first, "j") && after == Tok::Assign) {
            StringStatement s;
            s.position = first.position;
            Node i;
            i.op = Op::Var;
            i.value = 0;
            i.position = i.start = first.position;
            s.from = add(i);
            take();
            take();
            s.to = expression();
            if (s.to < 0)
                return false;
            return stringTail(s);
        }
        if (first.kind == Tok::LParen) {
            StringStatement s;
            s.position = first.position;
            take();
            {
                Nest nest(*this, first.position);
                if (!nest.ok)
                    return false;
                s.from = expression();
                if (s.from < 0 || !expect(Tok::Comma, "','"))
                    return false;
                s.to = expression();
                if (s.to < 0 || !expect(Tok::RParen, "')'"))
                    return false;
            }
            return stringTail(s);
        }
        if (first.kind == Tok::Ident && !reservedWords().contains(first.text) &&
            (after == Tok::Assign || isWord(peek(1), "in")))
            return declarationList();
        if (first.kind == Tok::Ident && first.text == QLatin1String("j"))
            return fail(peek(1).position, QStringLiteral("expected '=' after j"));
        if (first.kind == Tok::Ident && !reservedWords().contains(first.text))
            return fail(peek(1).position,
                        QStringLiteral("expected 'in' or '=' (a parameter is declared as "
                                       "%1 in [low, high))")
                            .arg(first.text));
        return fail(first.position, QStringLiteral("expected a string (j = … or (from, to)) or a "
                                                   "parameter (k in [0, n))"));
    }

    bool stringTail(StringStatement s) {
        if (isWord(peek(), "if")) {
            take();
            s.condition = expression();
            if (s.condition < 0)
                return false;
        }
        f_.strings.push_back(s);
        if (peek().kind == Tok::Comma) {
            take();
            return declarationList();
        }
        return true;
    }

    bool declarationList() {
        while (true) {
            if (!declaration())
                return false;
            if (peek().kind != Tok::Comma)
                return true;
            take();
        }
    }

    bool declaration() {
        const Token name = peek();
        if (name.kind != Tok::Ident)
            return fail(name.position, QStringLiteral("expected a parameter name"));
        if (reservedWords().contains(name.text))
            return fail(
                name.position,
                QStringLiteral("'%1' is a reserved word, not a parameter name").arg(name.text));
        take();
        Declaration d;
        d.key = name.text;
        d.position = name.position;
        if (peek().kind == Tok::Assign) {
            take();
            d.defaultExpr = expression();
            if (d.defaultExpr < 0)
                return false;
        }
        if (!expectWord("in"))
            return false;
        const Token open = peek();
        if (open.kind != Tok::LBracket && open.kind != Tok::LParen)
            return fail(open.position, QStringLiteral("expected '[' or '(' (a range such as "
                                                      "[0, n))"));
        take();
        d.lowOpen = open.kind == Tok::LParen;
        {
            Nest nest(*this, open.position);
            if (!nest.ok)
                return false;
            d.low = expression();
            if (d.low < 0 || !expect(Tok::Comma, "','"))
                return false;
            d.high = expression();
            if (d.high < 0)
                return false;
        }
        const Token close = peek();
        if (close.kind != Tok::RBracket && close.kind != Tok::RParen)
            return fail(close.position, QStringLiteral("expected ']' or ')'"));
        take();
        d.highOpen = close.kind == Tok::RParen;
        d.rangeText = text_.mid(open.position, close.position + 1 - open.position);
        for (const Declaration& other : f_.declarations)
            if (other.key == d.key)
                return fail(d.position,
                            QStringLiteral("parameter %1 is declared twice").arg(d.key));
        f_.declarations.push_back(d);
        return true;
    }

    // -- expressions
    int expression() {
        Nest nest(*this, peek().position);
        if (!nest.ok)
            return -1;
        return orExpression();
    }

    int orExpression() {
        int left = andExpression();
        while (left >= 0 && isWord(peek(), "or")) {
            const int position = take().position;
            const int right = andExpression();
            if (right < 0)
                return -1;
            left = binary(Op::Or, position, left, right);
        }
        return left;
    }

    int andExpression() {
        int left = notExpression();
        while (left >= 0 && isWord(peek(), "and")) {
            const int position = take().position;
            const int right = notExpression();
            if (right < 0)
                return -1;
            left = binary(Op::And, position, left, right);
        }
        return left;
    }

    int notExpression() {
        if (isWord(peek(), "not")) {
            const int position = peek().position;
            Nest nest(*this, position);
            if (!nest.ok)
                return -1;
            take();
            const int operand = notExpression();
            if (operand < 0)
                return -1;
            Node n;
            n.op = Op::Not;
            n.position = n.start = position;
            n.a = operand;
            return add(std::move(n));
        }
        return comparison();
    }

    static bool comparisonOp(Tok kind, Op* op) {
        switch (kind) {
        case Tok::Less:
            *op = Op::Lt;
            return true;
        case Tok::LessEq:
            *op = Op::Le;
            return true;
        case Tok::Greater:
            *op = Op::Gt;
            return true;
        case Tok::GreaterEq:
            *op = Op::Ge;
            return true;
        case Tok::EqEq:
            *op = Op::Eq;
            return true;
        case Tok::NotEq:
            *op = Op::Ne;
            return true;
        default:
            return false;
        }
    }

    int comparison() {
        const int left = sum();
        Op op = Op::Lt;
        if (left < 0 || !comparisonOp(peek().kind, &op))
            return left;
        const int position = take().position;
        const int right = sum();
        if (right < 0)
            return -1;
        Op again = Op::Lt;
        if (comparisonOp(peek().kind, &again)) {
            fail(peek().position,
                 QStringLiteral("comparisons cannot be chained (write a < b and b < c)"));
            return -1;
        }
        if (peek().kind == Tok::Assign) {
            fail(peek().position, QStringLiteral("unexpected '=' (compare with ==)"));
            return -1;
        }
        return binary(op, position, left, right);
    }

    int sum() {
        int left = product();
        while (left >= 0 && (peek().kind == Tok::Plus || peek().kind == Tok::Minus)) {
            const Token& t = take();
            const Op op = t.kind == Tok::Plus ? Op::Add : Op::Sub;
            const int right = product();
            if (right < 0)
                return -1;
            left = binary(op, t.position, left, right);
        }
        return left;
    }

    int product() {
        int left = unary();
        while (left >= 0 &&
               (peek().kind == Tok::Star || peek().kind == Tok::Slash || isWord(peek(), "mod"))) {
            const Token& t = take();
            const Op op = t.kind == Tok::Star ? Op::Mul : t.kind == Tok::Slash ? Op::Div : Op::Mod;
            const int right = unary();
            if (right < 0)
                return -1;
            left = binary(op, t.position, left, right);
        }
        return left;
    }

    int unary() {
        if (peek().kind == Tok::Minus || peek().kind == Tok::Plus) {
            const Token t = peek();
            Nest nest(*this, t.position);
            if (!nest.ok)
                return -1;
            take();
            const int operand = unary();
            if (operand < 0 || t.kind == Tok::Plus)
                return operand;
            Node n;
            n.op = Op::Neg;
            n.position = n.start = t.position;
            n.a = operand;
            return add(std::move(n));
        }
        return primary();
    }

    int primary() {
        const Token t = peek();
        switch (t.kind) {
        case Tok::Number: {
            take();
            Node n;
            n.op = Op::Number;
            n.position = n.start = t.position;
            n.value = t.number;
            return add(std::move(n));
        }
        case Tok::LParen: {
            take();
            const int inner = expression();
            if (inner < 0 || !expect(Tok::RParen, "')'"))
                return -1;
            return inner;
        }
        case Tok::Ident:
            break;
        case Tok::End:
        case Tok::Newline:
            fail(t.position, QStringLiteral("unexpected %1: expected a number, a variable or "
                                            "'('")
                                 .arg(describe(t)));
            return -1;
        default:
            fail(t.position, QStringLiteral("unexpected %1: expected a number, a variable or '('")
                                 .arg(describe(t)));
            return -1;
        }
        if (t.text == QLatin1String("if"))
            return conditional();
        if (isFunctionName(t.text))
            return call();
        if (t.text == QLatin1String("mod") || t.text == QLatin1String("and") ||
            t.text == QLatin1String("or") || t.text == QLatin1String("then") ||
            t.text == QLatin1String("else") || t.text == QLatin1String("in") ||
            t.text == QLatin1String("proportional")) {
            fail(t.position, QStringLiteral("unexpected '%1': expected a number, a variable or '('")
                                 .arg(t.text));
            return -1;
        }
        take();
        if (peek().kind == Tok::LParen) {
            fail(t.position,
                 QStringLiteral("unknown function '%1' (known: floor, ceil, min, max, abs, gcd)")
                     .arg(t.text));
            return -1;
        }
        Node n;
        n.op = Op::Name;
        n.position = n.start = t.position;
        n.name = t.text;
        return add(std::move(n));
    }

    int conditional() {
        const Token t = take(); // if
        Nest nest(*this, t.position);
        if (!nest.ok)
            return -1;
        Node n;
        n.op = Op::If;
        n.position = n.start = t.position;
        n.a = expression();
        if (n.a < 0 || !expectWord("then"))
            return -1;
        n.b = expression();
        if (n.b < 0 || !expectWord("else"))
            return -1;
        n.c = expression();
        if (n.c < 0)
            return -1;
        return add(std::move(n));
    }

    int call() {
        const Token name = take();
        if (peek().kind != Tok::LParen) {
            fail(peek().position, QStringLiteral("expected '(' after %1").arg(name.text));
            return -1;
        }
        take();
        Nest nest(*this, name.position);
        if (!nest.ok)
            return -1;
        std::vector<int> args;
        while (true) {
            const int arg = expression();
            if (arg < 0)
                return -1;
            args.push_back(arg);
            if (peek().kind == Tok::Comma) {
                take();
                continue;
            }
            if (!expect(Tok::RParen, "')' or ','"))
                return -1;
            break;
        }
        Node n;
        n.position = n.start = name.position;
        const int count = int(args.size());
        auto arity = [&](const char* wanted) {
            fail(name.position, QStringLiteral("%1 takes %2 (got %3)")
                                    .arg(name.text, QLatin1String(wanted))
                                    .arg(count));
            return -1;
        };
        if (name.text == QLatin1String("floor") || name.text == QLatin1String("ceil")) {
            if (count != 1)
                return arity("1 argument");
            n.op = name.text == QLatin1String("floor") ? Op::Floor : Op::Ceil;
            const Node& arg = f_.nodes[size_t(args[0])];
            if (arg.op == Op::Div) { // floor(a / b): the exact quotient rounded
                n.a = arg.a;
                n.b = arg.b;
            } else {
                n.a = args[0];
            }
        } else if (name.text == QLatin1String("abs")) {
            if (count != 1)
                return arity("1 argument");
            n.op = Op::Abs;
            n.a = args[0];
        } else if (name.text == QLatin1String("gcd")) {
            if (count != 2)
                return arity("2 arguments");
            n.op = Op::Gcd;
            n.a = args[0];
            n.b = args[1];
        } else {
            if (count < 2)
                return arity("at least 2 arguments");
            n.op = name.text == QLatin1String("min") ? Op::Min : Op::Max;
            n.args = std::move(args);
        }
        return add(std::move(n));
    }

    // -- names
    /// Resolves the names below `root`; countsOnly: a declaration's default or bound (n, m, N and
    /// numbers only). Iterative: the tree may be deep.
    bool resolveTree(int root, bool countsOnly, bool* usesCounts) {
        std::vector<int> stack{root};
        while (!stack.empty()) {
            Node& node = f_.nodes[size_t(stack.back())];
            stack.pop_back();
            for (int child : {node.a, node.b, node.c})
                if (child >= 0)
                    stack.push_back(child);
            for (int child : node.args)
                stack.push_back(child);
            if (node.op == Op::Var && node.value != 0 && usesCounts)
                *usesCounts = true;
            if (node.op != Op::Name)
                continue;
            const QString& name = node.name;
            int var = -1;
            if (name == QLatin1String("i"))
                var = 0;
            else if (name == QLatin1String("n"))
                var = 1;
            else if (name == QLatin1String("m"))
                var = 2;
            else if (name == QLatin1String("N"))
                var = 3;
            if (var >= 0) {
                if (countsOnly && var == 0)
                    return fail(node.position,
                                QStringLiteral("a parameter's range and default may use only n, "
                                               "m and N"));
                node.op = Op::Var;
                node.value = var;
                if (var != 0 && usesCounts)
                    *usesCounts = true;
                continue;
            }
            if (name == QLatin1String("j"))
                return fail(node.position, QStringLiteral("j is not a variable: j = … gives the "
                                                          "hole of the second sector"));
            int param = -1;
            for (size_t k = 0; k < f_.declarations.size(); ++k)
                if (f_.declarations[k].key == name)
                    param = int(k);
            if (param < 0)
                return fail(node.position,
                            QStringLiteral("unknown variable '%1' (known: i, n, m, N%2)")
                                .arg(name, declaredList()));
            if (countsOnly)
                return fail(node.position,
                            QStringLiteral("a parameter's range and default may use only n, m "
                                           "and N, not the parameter %1")
                                .arg(name));
            node.op = Op::Param;
            node.value = param;
        }
        return true;
    }

    QString declaredList() const {
        QString list;
        for (const Declaration& d : f_.declarations)
            list += QStringLiteral(", ") + d.key;
        return list;
    }

    bool resolve() {
        for (const StringStatement& s : f_.strings)
            for (int root : {s.from, s.to, s.condition})
                if (root >= 0 && !resolveTree(root, false, nullptr))
                    return false;
        return true;
    }

    /// Declarations: names resolved; constant bounds and defaults evaluated now (their errors
    /// are syntax-time errors).
    bool checkDeclarations() {
        for (const Declaration& d : f_.declarations) {
            FormulaParameter p;
            p.key = d.key;
            p.rangeText = d.rangeText;
            p.position = d.position;
            bool boundsUseCounts = false, defaultUsesCounts = false;
            Int constantLow = 0, constantHigh = 0;
            if (!resolveTree(d.low, true, &boundsUseCounts) ||
                !resolveTree(d.high, true, &boundsUseCounts))
                return false;
            const int defaultRoot = d.defaultExpr >= 0 ? d.defaultExpr : d.low;
            if (d.defaultExpr >= 0 && !resolveTree(d.defaultExpr, true, &defaultUsesCounts))
                return false;
            if (d.defaultExpr < 0)
                resolveTree(d.low, true, &defaultUsesCounts);
            if (!boundsUseCounts) {
                FormulaError error;
                Evaluator e(f_, &error);
                Int low = 0, high = 0;
                if (!e.eval(d.low, &low) || !e.eval(d.high, &high)) {
                    f_.parseError = error;
                    failed_ = true;
                    return false;
                }
                if ((d.lowOpen && low == kIntMax) || (d.highOpen && high == kIntMin) ||
                    low + (d.lowOpen ? 1 : 0) > high - (d.highOpen ? 1 : 0))
                    return fail(
                        d.position,
                        QStringLiteral("the range %1 of %2 is empty").arg(d.rangeText, d.key));
                constantLow = low + (d.lowOpen ? 1 : 0);
                constantHigh = high - (d.highOpen ? 1 : 0);
            }
            p.rangeIsConstant = !boundsUseCounts;
            p.defaultIsConstant = !defaultUsesCounts;
            if (p.defaultIsConstant) {
                FormulaError error;
                Evaluator e(f_, &error);
                Int value = 0;
                if (!e.eval(defaultRoot, &value)) {
                    f_.parseError = error;
                    failed_ = true;
                    return false;
                }
                if (d.defaultExpr < 0 && d.lowOpen && value == kIntMax)
                    return fail(d.position, QStringLiteral("the range of %1 overflows").arg(d.key));
                if (d.defaultExpr < 0 && d.lowOpen)
                    ++value; // no default: the lowest value of the range
                if (value < std::numeric_limits<int>::min() ||
                    value > std::numeric_limits<int>::max())
                    return fail(f_.nodes[size_t(defaultRoot)].start,
                                QStringLiteral("the default of %1 is too large").arg(d.key));
                if (!boundsUseCounts && (value < constantLow || value > constantHigh))
                    return fail(f_.nodes[size_t(defaultRoot)].start,
                                QStringLiteral("the default %1 of %2 is outside its range %3")
                                    .arg(value)
                                    .arg(d.key, d.rangeText));
                p.defaultValue = int(value);
            }
            f_.parameters << p;
        }
        return true;
    }

    Impl& f_;
    const QString& text_;
    std::vector<Token> tokens_;
    size_t at_ = 0;
    int depth_ = 0;
    bool failed_ = false;
};

const Impl& invalidImpl() {
    static const Impl impl;
    return impl;
}

/// The counts as the formula sees them: n, m, N (all N for a proportional formula).
void setCounts(const Impl& f, int fromCount, int toCount, Evaluator& e) {
    const int count = std::max(fromCount, toCount);
    e.vars[1] = f.proportional ? count : fromCount;
    e.vars[2] = f.proportional ? count : toCount;
    e.vars[3] = count;
}

QString countsText(const Impl& f, int fromCount, int toCount) {
    if (f.proportional)
        return QStringLiteral("N = %1").arg(std::max(fromCount, toCount));
    return QStringLiteral("n = %1, m = %2").arg(fromCount).arg(toCount);
}

int declarationIndex(const Impl& f, const QString& key) {
    for (size_t k = 0; k < f.declarations.size(); ++k)
        if (f.declarations[k].key == key)
            return int(k);
    return -1;
}

bool rangeOf(const Impl& f, int index, int fromCount, int toCount, Int* low, Int* high,
             FormulaError* error) {
    const Declaration& d = f.declarations[size_t(index)];
    Evaluator e(f, error);
    setCounts(f, fromCount, toCount, e);
    if (!e.eval(d.low, low) || !e.eval(d.high, high))
        return false;
    if (d.lowOpen && __builtin_add_overflow(*low, Int(1), low))
        return e.fail(d.position, QStringLiteral("the range of %1 overflows").arg(d.key));
    if (d.highOpen && __builtin_sub_overflow(*high, Int(1), high))
        return e.fail(d.position, QStringLiteral("the range of %1 overflows").arg(d.key));
    if (*low > *high) {
        if (error)
            *error = errorAt(f.text, d.position,
                             QStringLiteral("the range %1 of %2 is empty for %3")
                                 .arg(d.rangeText, d.key, countsText(f, fromCount, toCount)));
        return false;
    }
    return true;
}

bool defaultOf(const Impl& f, int index, int fromCount, int toCount, Int* value,
               FormulaError* error) {
    const Declaration& d = f.declarations[size_t(index)];
    Evaluator e(f, error);
    setCounts(f, fromCount, toCount, e);
    if (d.defaultExpr >= 0)
        return e.eval(d.defaultExpr, value);
    if (!e.eval(d.low, value))
        return false;
    if (d.lowOpen && __builtin_add_overflow(*value, Int(1), value))
        return e.fail(d.position, QStringLiteral("the range of %1 overflows").arg(d.key));
    return true;
}

} // namespace

struct PatternFormula::Impl : FormulaData {};

PatternFormula::PatternFormula() = default;
PatternFormula::~PatternFormula() = default;
PatternFormula::PatternFormula(const PatternFormula&) = default;
PatternFormula& PatternFormula::operator=(const PatternFormula&) = default;

PatternFormula PatternFormula::parse(const QString& text, FormulaError* error) {
    auto impl = std::make_shared<Impl>();
    impl->text = text;
    Parser parser(*impl);
    impl->valid = parser.run();
    if (!impl->valid) {
        impl->nodes.clear();
        impl->strings.clear();
        impl->declarations.clear();
        impl->parameters.clear();
        impl->proportional = false;
    }
    if (error)
        *error = impl->parseError;
    PatternFormula formula;
    formula.impl_ = std::move(impl);
    return formula;
}

bool PatternFormula::isValid() const {
    return impl_ && impl_->valid;
}

const QString& PatternFormula::text() const {
    return impl_ ? impl_->text : invalidImpl().text;
}

const QList<FormulaParameter>& PatternFormula::parameters() const {
    return impl_ ? impl_->parameters : invalidImpl().parameters;
}

const FormulaError& PatternFormula::parseError() const {
    return impl_ ? impl_->parseError : invalidImpl().parseError;
}

bool PatternFormula::isProportional() const {
    return impl_ && impl_->proportional;
}

namespace {

FormulaError notValid(const FormulaError& parseError) {
    if (parseError.isError())
        return parseError;
    FormulaError e;
    e.message = QStringLiteral("no formula");
    return e;
}

bool countsValid(int fromCount, int toCount, FormulaError* error) {
    if (fromCount >= 1 && toCount >= 1)
        return true;
    if (error) {
        *error = {};
        error->message = QStringLiteral("both sectors need at least one hole (got %1 and %2)")
                             .arg(fromCount)
                             .arg(toCount);
    }
    return false;
}

bool toInt(Int value, int* out) {
    if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
        return false;
    *out = int(value);
    return true;
}

} // namespace

bool PatternFormula::parameterRange(const QString& key, int fromCount, int toCount, int* minimum,
                                    int* maximum, FormulaError* error) const {
    if (!isValid()) {
        if (error)
            *error = notValid(parseError());
        return false;
    }
    if (!countsValid(fromCount, toCount, error))
        return false;
    const int index = declarationIndex(*impl_, key);
    if (index < 0) {
        if (error) {
            *error = {};
            error->message = QStringLiteral("the formula declares no parameter '%1'").arg(key);
        }
        return false;
    }
    Int low = 0, high = 0;
    if (!rangeOf(*impl_, index, fromCount, toCount, &low, &high, error))
        return false;
    // Bounds beyond int are clamped: parameter values are ints.
    low = std::clamp<Int>(low, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    high = std::clamp<Int>(high, std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    if (minimum)
        *minimum = int(low);
    if (maximum)
        *maximum = int(high);
    return true;
}

bool PatternFormula::parameterDefault(const QString& key, int fromCount, int toCount, int* value,
                                      FormulaError* error) const {
    if (!isValid()) {
        if (error)
            *error = notValid(parseError());
        return false;
    }
    if (!countsValid(fromCount, toCount, error))
        return false;
    const int index = declarationIndex(*impl_, key);
    if (index < 0) {
        if (error) {
            *error = {};
            error->message = QStringLiteral("the formula declares no parameter '%1'").arg(key);
        }
        return false;
    }
    Int v = 0;
    if (!defaultOf(*impl_, index, fromCount, toCount, &v, error))
        return false;
    int result = 0;
    if (!toInt(v, &result)) {
        if (error)
            *error = errorAt(impl_->text, impl_->declarations[size_t(index)].position,
                             QStringLiteral("the default of %1 is too large").arg(key));
        return false;
    }
    if (value)
        *value = result;
    return true;
}

bool PatternFormula::evaluate(int fromCount, int toCount, const QMap<QString, int>& parameterValues,
                              std::vector<AnchorPair>* out, FormulaError* error) const {
    if (!isValid()) {
        if (error)
            *error = notValid(parseError());
        return false;
    }
    if (!countsValid(fromCount, toCount, error))
        return false;
    const Impl& f = *impl_;
    for (auto it = parameterValues.begin(); it != parameterValues.end(); ++it) {
        if (declarationIndex(f, it.key()) < 0) {
            if (error) {
                *error = {};
                error->message =
                    QStringLiteral("the formula declares no parameter '%1'").arg(it.key());
            }
            return false;
        }
    }
    Evaluator e(f, error);
    setCounts(f, fromCount, toCount, e);
    e.params.resize(f.declarations.size());
    for (size_t k = 0; k < f.declarations.size(); ++k) {
        const Declaration& d = f.declarations[k];
        Int low = 0, high = 0;
        if (!rangeOf(f, int(k), fromCount, toCount, &low, &high, error))
            return false;
        Int value = 0;
        if (parameterValues.contains(d.key))
            value = parameterValues.value(d.key);
        else if (!defaultOf(f, int(k), fromCount, toCount, &value, error))
            return false;
        if (value < low || value > high) {
            if (error)
                *error = errorAt(f.text, d.position,
                                 QStringLiteral("%1 = %2 is outside its range %3 (%4 to %5 for %6)")
                                     .arg(d.key)
                                     .arg(value)
                                     .arg(d.rangeText)
                                     .arg(low)
                                     .arg(high)
                                     .arg(countsText(f, fromCount, toCount)));
            return false;
        }
        e.params[k] = value;
    }
    const int n = int(e.vars[1]);
    const int m = int(e.vars[2]);
    std::vector<AnchorPair> pairs;
    int emitted = 0;
    for (int i = 0; i < n; ++i) {
        e.vars[0] = i;
        e.context = QStringLiteral(" (at i = %1)").arg(i);
        for (const StringStatement& s : f.strings) {
            Int condition = 1;
            if (s.condition >= 0 && !e.eval(s.condition, &condition))
                return false;
            if (condition == 0)
                continue;
            Int from = 0, to = 0;
            if (!e.eval(s.from, &from) || !e.eval(s.to, &to))
                return false;
            const auto outside = [&](int node, Int value, int holes, const char* which) {
                return e.fail(
                    f.nodes[size_t(node)].start,
                    QStringLiteral("hole %1 of the %2 sector does not exist: it has %3 "
                                   "holes, 0 to %4%5")
                        .arg(value)
                        .arg(QLatin1String(which))
                        .arg(holes)
                        .arg(holes - 1)
                        .arg(f.proportional
                                 ? QStringLiteral(" (the rule runs on N = %1 holes)").arg(holes)
                                 : QString()));
            };
            if (from < 0 || from >= n)
                return outside(s.from, from, n, "first");
            if (to < 0 || to >= m)
                return outside(s.to, to, m, "second");
            if (++emitted > kMaxStringsPerStringing)
                return e.fail(s.position,
                              QStringLiteral("more than %1 strings").arg(kMaxStringsPerStringing));
            pairs.push_back({int(from), int(to)});
        }
    }
    // Proportional mapping, then duplicates removed (first occurrence kept).
    std::vector<AnchorPair> result;
    result.reserve(pairs.size());
    QSet<qint64> seen;
    const int count = std::max(fromCount, toCount);
    for (const AnchorPair& pair : pairs) {
        const AnchorPair mapped = f.proportional
                                      ? AnchorPair{proportionalIndex(pair.from, fromCount, count),
                                                   proportionalIndex(pair.to, toCount, count)}
                                      : pair;
        const qint64 key = (qint64(mapped.from) << 32) | qint64(mapped.to);
        if (seen.contains(key))
            continue;
        seen.insert(key);
        result.push_back(mapped);
    }
    if (out)
        *out = std::move(result);
    if (error)
        *error = {};
    return true;
}

} // namespace model
