using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;

namespace Polimi.ShaderEvo.Editor.Tests
{
    /// <summary>
    /// One line per public type and member of the Unity stubs, in C#'s words: what <c>UnityApi.tsv</c>
    /// lists and compares, member by member, with Unity 2022.3's reference source.
    /// </summary>
    internal static class UnityApiSignature
    {
        private const BindingFlags Declared = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;

        /// <summary>Every line of <paramref name="stubs"/>, sorted.</summary>
        public static IEnumerable<string> Of(Assembly stubs)
        {
            var lines = new List<string>();
            foreach (var type in stubs.GetTypes().Where(t => t.IsPublic || t.IsNestedPublic))
            {
                lines.Add(Header(type));
                if (type.IsEnum)
                {
                    foreach (var name in Enum.GetNames(type))
                        lines.Add($"{Name(type)}.{name} = {Convert.ToInt64(Enum.Parse(type, name))}");
                    continue;
                }
                if (typeof(Delegate).IsAssignableFrom(type))
                {
                    var invoke = type.GetMethod("Invoke")!;
                    if (type.IsGenericTypeDefinition)
                        lines[lines.Count - 1] = lines[lines.Count - 1].Substring(0, lines[lines.Count - 1].IndexOf('<')) + "<" + string.Join(", ", type.GetGenericArguments().Select(a =>
                            ((a.GenericParameterAttributes & GenericParameterAttributes.Contravariant) != 0 ? "in " : "") + a.Name)) + ">";
                    lines[lines.Count - 1] += $"({Parameters(invoke)}) : {Name(invoke.ReturnType)}";
                    continue;
                }
                foreach (var member in type.GetMembers(Declared).Where(Visible))
                    if (Line(type, member) is string line) lines.Add(line);
            }
            return lines.OrderBy(l => l, StringComparer.Ordinal);
        }

        private static bool Visible(MemberInfo member) => member switch
        {
            MethodBase method => method.IsPublic || method.IsFamily,
            FieldInfo field => field.IsPublic || field.IsFamily,
            PropertyInfo property => property.GetAccessors(true).Any(a => a.IsPublic || a.IsFamily),
            Type nested => nested.IsNestedPublic,
            _ => false,
        };

        private static string Header(Type type)
        {
            string kind = type.IsEnum ? (type.GetCustomAttributes(typeof(FlagsAttribute), false).Length > 0 ? "[Flags] enum" : "enum")
                : type.IsInterface ? "interface"
                : type.IsValueType ? "struct"
                : typeof(Delegate).IsAssignableFrom(type) ? "delegate"
                : type.IsAbstract && type.IsSealed ? "static class"
                : type.IsAbstract ? "abstract class"
                : type.IsSealed ? "sealed class" : "class";
            string line = $"{kind} {Name(type)}";
            if (type.IsClass && !typeof(Delegate).IsAssignableFrom(type))
            {
                var bases = new List<string>();
                if (type.BaseType != null && type.BaseType != typeof(object)) bases.Add(Name(type.BaseType));
                bases.AddRange(DeclaredInterfaces(type).Select(Name));
                if (bases.Count > 0) line += " : " + string.Join(", ", bases);
            }
            else if (type.IsInterface && DeclaredInterfaces(type).Any()) line += " : " + string.Join(", ", DeclaredInterfaces(type).Select(Name));
            var constraints = type.IsGenericTypeDefinition ? Constraints(type.GetGenericArguments()) : "";
            return line + constraints;
        }

        private static IEnumerable<Type> DeclaredInterfaces(Type type) =>
            type.GetInterfaces().Where(i => type.BaseType == null || !i.IsAssignableFrom(type.BaseType)).OrderBy(i => i.Name, StringComparer.Ordinal);

        private static string? Line(Type owner, MemberInfo member)
        {
            string on = Name(owner);
            switch (member)
            {
                case ConstructorInfo constructor:
                    return $"{Access(constructor)}{on}({Parameters(constructor)})";
                case MethodInfo method when method.IsSpecialName && !method.Name.StartsWith("op_", StringComparison.Ordinal):
                    return null; // property accessors
                case MethodInfo method:
                    string generic = method.IsGenericMethodDefinition ? "<" + string.Join(", ", method.GetGenericArguments().Select(a => a.Name)) + ">" : "";
                    string modifiers = owner.IsInterface ? "" : (method.IsStatic ? "static " : "") + (method.IsAbstract ? "abstract " : method.IsVirtual && !method.IsFinal && method.GetBaseDefinition() == method ? "virtual " : method.GetBaseDefinition() != method ? "override " : "");
                    string extension = method.IsDefined(typeof(System.Runtime.CompilerServices.ExtensionAttribute), false) ? "this " : "";
                    string constraints = method.IsGenericMethodDefinition ? Constraints(method.GetGenericArguments()) : "";
                    return $"{Access(method)}{modifiers}{on}.{method.Name}{generic}({extension}{Parameters(method)}) : {Name(method.ReturnType)}{constraints}";
                case PropertyInfo property:
                    var accessors = new List<string>();
                    if (property.GetMethod is MethodInfo get && (get.IsPublic || get.IsFamily)) accessors.Add(Access(get) + "get;");
                    if (property.SetMethod is MethodInfo set && (set.IsPublic || set.IsFamily)) accessors.Add(Access(set) + "set;");
                    var any = property.GetAccessors(true)[0];
                    string stat = any.IsStatic ? "static " : "";
                    string virt = !owner.IsInterface && any.IsVirtual && !any.IsFinal && any.GetBaseDefinition() == any ? "virtual " : "";
                    var index = property.GetIndexParameters();
                    string name = index.Length == 0 ? property.Name : "this[" + string.Join(", ", index.Select(p => $"{Name(p.ParameterType)} {p.Name}")) + "]";
                    return $"{stat}{virt}{on}.{name} : {Name(property.PropertyType)} {{ {string.Join(" ", accessors)} }}";
                case FieldInfo field:
                    string kind = field.IsLiteral ? "const " : field.IsStatic ? "static " : "";
                    return $"{Access(field)}{kind}{on}.{field.Name} : {Name(field.FieldType)}";
                case Type:
                    return null; // nested types have lines of their own
                default:
                    return null;
            }
        }

        private static string Access(MethodBase method) => method.IsFamily ? "protected " : "";

        private static string Access(FieldInfo field) => field.IsFamily ? "protected " : "";

        private static string Parameters(MethodBase method) => string.Join(", ", method.GetParameters().Select(p =>
        {
            string prefix = p.IsDefined(typeof(ParamArrayAttribute), false) ? "params " : p.IsOut ? "out " : p.ParameterType.IsByRef ? "ref " : "";
            var type = p.ParameterType.IsByRef ? p.ParameterType.GetElementType()! : p.ParameterType;
            string text = $"{prefix}{Name(type)} {p.Name}";
            if (p.HasDefaultValue) text += " = " + Literal(p.DefaultValue, type);
            return text;
        }));

        private static string Literal(object? value, Type type)
        {
            if (value == null) return "null";
            if (type.IsEnum) return $"{Name(type)}.{Enum.GetName(type, value)}";
            return value switch
            {
                bool b => b ? "true" : "false",
                string s => "\"" + s + "\"",
                float f => f.ToString(System.Globalization.CultureInfo.InvariantCulture),
                _ => Convert.ToString(value, System.Globalization.CultureInfo.InvariantCulture)!,
            };
        }

        private static string Constraints(Type[] arguments)
        {
            var clauses = new List<string>();
            foreach (var argument in arguments)
            {
                var parts = argument.GetGenericParameterConstraints().Select(Name).ToList();
                if ((argument.GenericParameterAttributes & GenericParameterAttributes.DefaultConstructorConstraint) != 0 && !argument.IsValueType) parts.Add("new()");
                if (parts.Count > 0) clauses.Add($" where {argument.Name} : {string.Join(", ", parts)}");
            }
            return string.Concat(clauses);
        }

        /// <summary>A type as C# names it (keywords for the built-in ones, full names for the rest).</summary>
        private static string Name(Type type)
        {
            if (type.IsArray) return Name(type.GetElementType()!) + "[]";
            if (type.IsGenericParameter) return type.Name;
            var keyword = Keyword(type);
            if (keyword != null) return keyword;
            string name = type.IsNested ? Name(type.DeclaringType!) + "." + type.Name : type.Namespace + "." + type.Name;
            int tick = name.IndexOf('`');
            if (tick >= 0) name = name.Substring(0, tick);
            if (type.IsGenericType) name += "<" + string.Join(", ", type.GetGenericArguments().Select(Name)) + ">";
            return name;
        }

        private static string? Keyword(Type type) =>
            type == typeof(void) ? "void" : type == typeof(bool) ? "bool" : type == typeof(byte) ? "byte" : type == typeof(int) ? "int"
            : type == typeof(long) ? "long" : type == typeof(float) ? "float" : type == typeof(double) ? "double"
            : type == typeof(string) ? "string" : type == typeof(object) ? "object" : null;
    }
}
